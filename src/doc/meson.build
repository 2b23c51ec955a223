# What `meson install` puts beside the program: its manual page, the shipped scenes (found by
# name, src/lang/words/scene_path.c), the README the manual points at for the model, and bash
# completion of the options.
man_page = configure_file(input : 'fingerbench.1.in', output : 'fingerbench.1',
  configuration : {'VERSION' : meson.project_version(),
                   'DATADIR' : get_option('prefix') / get_option('datadir')})
install_man(man_page)
# Less what demo_spring_export.scene and demo_print.scene write beside themselves when the tests
# replay them (.gitignore).
install_subdir('../../scenes', install_dir : get_option('datadir') / 'fingerbench',
  exclude_files : ['demo_spring_mcp.stl', 'demo_spring_dip.stl', 'demo_spring_dip.scad',
                   'demo_spring_print.stl'])
install_data('../../README.md', install_dir : get_option('datadir') / 'doc' / 'fingerbench')
install_data('fingerbench.bash', rename : 'fingerbench',
  install_dir : get_option('datadir') / 'bash-completion' / 'completions')
