model_sources = files(
  'model/error.c',
  'model/array.c',
  'model/materials.c',
  'model/spring.c',
  'model/spring_mesh.c',
  'model/muscle.c',
  'model/schedule.c',
  'model/config.c',
  'model/finger.c',
  'model/dynamics.c',
  'model/rosenbrock.c',
  'model/summary.c',
  'model/control.c',
  'model/sim.c',
  'lang/units.c',
  'lang/params.c',
  'lang/strutil.c',
  'lang/lexer.c',
  'lang/textfile.c',
  'lang/samples_file.c',
  'lang/csv.c',
  'lang/script.c',
  'lang/session.c',
  'lang/pending.c',
  'lang/confine.c',
  'lang/outfile.c',
  'lang/save.c',
  'lang/cmd_util.c',
  'lang/quantity.c',
  'lang/cmd_settings.c',
  'lang/cmd_input.c',
  'lang/cmd_time.c',
  'lang/cmd_output.c',
  'lang/report.c',
  'lang/cmd_files.c',
  'lang/cmd_control.c',
  'lang/tune.c',
  'lang/rerun.c',
  'lang/spring_export.c',
  'lang/job.c',
  'lang/shard.c',
  'lang/sweep.c',
  'lang/solve.c',
  'lang/commands.c',
  'lang/help.c',
)

fb_lib = static_library('fingerbench', model_sources,
  include_directories : inc,
  dependencies : [gsl_dep, m_dep, threads_dep])

fb_dep = declare_dependency(link_with : fb_lib, include_directories : inc,
  dependencies : [gsl_dep, m_dep, threads_dep])

embed = executable('embed', 'tools/embed.c', native : true)
default_scene_c = custom_target('default_scene',
  input : '../scenes/default.scene',
  output : 'default_scene.c',
  command : [embed, '@INPUT@', '@OUTPUT@', 'fb_default_scene'])

loop_source = files('tui/loop.c', 'tui/background.c')

tui_sources = files(
  'tui/theme_choice.c',
  'tui/theme.c',
  'tui/canvas.c',
  'tui/figure_fit.c',
  'tui/history.c',
  'tui/plot.c',
  'tui/figure.c',
  'tui/panel.c',
  'tui/keys.c',
  'tui/cmdline.c',
  'tui/pager.c',
  'tui/tui.c',
)

fingerbench_exe = executable('fingerbench',
  'main.c', 'headless.c', default_scene_c, tui_sources, loop_source,
  include_directories : [inc, include_directories('.')],
  c_args : ['-DFB_VERSION="' + meson.project_version() + '"'],
  dependencies : [fb_dep, ncurses_dep, readline_dep, threads_dep],
  install : true)
