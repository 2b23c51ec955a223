# Where the shipped scenes are installed, for src/lang/words/scene_path.c: at the prefix, and relative
# to the program (tried first, so that a staged or moved install finds its own). Project-wide,
# because the tests and fuzzers compile the library's sources themselves.
scene_dir_rel = ''
if not get_option('bindir').startswith('/') and not get_option('datadir').startswith('/')
  up = []
  foreach part : get_option('bindir').split('/')
    if part not in ['', '.']
      up += '..'
    endif
  endforeach
  scene_dir_rel = '/'.join(up + [get_option('datadir'), 'fingerbench', 'scenes'])
endif
add_project_arguments(
  '-DFB_SCENE_DIR="' + (get_option('prefix') / get_option('datadir') / 'fingerbench' / 'scenes') + '"',
  '-DFB_SCENE_DIR_FROM_BIN="' + scene_dir_rel + '"',
  language : 'c')

# The library, one list per layer (see README, Layout): base needs nothing of ours, the model
# needs base, the language needs both.
base_sources = files(
  'base/error.c',
  'base/array.c',
  'base/strutil.c',
  'base/quote.c',
  'base/textfile.c',
  'base/csvread.c',
  'base/clock.c',
  'base/heap.c',
  'base/numfmt.c',
)
model_sources = files(
  'model/materials.c',
  'model/spring.c',
  'model/spring_mesh.c',
  'model/spring_design.c',
  'model/muscle.c',
  'model/thermal.c',
  'model/schedule.c',
  'model/config.c',
  'model/contact.c',
  'model/finger.c',
  'model/dynamics.c',
  'model/rosenbrock.c',
  'model/summary.c',
  'model/spread.c',
  'model/control.c',
  'model/sim.c',
)
lang_sources = files(
  'lang/words/units.c',
  'lang/words/params.c',
  'lang/words/lexer.c',
  'lang/words/scene_path.c',
  'lang/outputs/samples_file.c',
  'lang/words/columns.c',
  'lang/outputs/csv.c',
  'lang/interpreter/script.c',
  'lang/interpreter/session.c',
  'lang/interpreter/test_hook.c',
  'lang/interpreter/pending.c',
  'lang/interpreter/confine.c',
  'lang/outputs/outfile.c',
  'lang/interpreter/save.c',
  'lang/interpreter/cmd_util.c',
  'lang/interpreter/quantity.c',
  'lang/verbs/cmd_object.c',
  'lang/verbs/cmd_settings.c',
  'lang/verbs/cmd_heat.c',
  'lang/verbs/cmd_design.c',
  'lang/verbs/cmd_input.c',
  'lang/interpreter/input_forms.c',
  'lang/verbs/cmd_time.c',
  'lang/verbs/cmd_output.c',
  'lang/verbs/report.c',
  'lang/verbs/cmd_files.c',
  'lang/verbs/cmd_control.c',
  'lang/verbs/cmd_tune.c',
  'lang/studies/cmd_fit.c',
  'lang/interpreter/knob.c',
  'lang/studies/rerun.c',
  'lang/outputs/spring_export.c',
  'lang/studies/job.c',
  'lang/outputs/shard.c',
  'lang/studies/cmd_sweep.c',
  'lang/studies/cmd_spread.c',
  'lang/studies/spread_band.c',
  'lang/studies/cmd_solve.c',
  'lang/outputs/trace_file.c',
  'lang/studies/trace_check.c',
  'lang/outputs/plot_axis.c',
  'lang/outputs/plot_modes.c',
  'lang/outputs/chart.c',
  'lang/outputs/thin.c',
  'lang/outputs/sweep_result.c',
  'lang/verbs/figure_export.c',
  'lang/verbs/commands.c',
  'lang/interpreter/grammar.c',
  'lang/words/args.c',
  'lang/verbs/help.c',
)
library_sources = [base_sources, model_sources, lang_sources]

fb_lib = static_library('fingerbench', library_sources,
  include_directories : inc,
  dependencies : [gsl_dep, m_dep, threads_dep])

fb_dep = declare_dependency(link_with : fb_lib, include_directories : inc,
  dependencies : [gsl_dep, m_dep, threads_dep])

embed = executable('embed', 'tools/embed.c', native : true)
default_scene_c = custom_target('default_scene',
  input : '../scenes/default.scene',
  output : 'default_scene.c',
  command : [embed, '@INPUT@', '@OUTPUT@', 'fb_default_scene'])

# key_text.c: the loop's session answers `help keys` from the keys' words (curses-free).
loop_source = files('tui/loop.c', 'tui/background.c', 'key_text.c')

tui_sources = files(
  'tui/theme_choice.c',
  'tui/theme.c',
  'tui/palette.c',
  'tui/canvas.c',
  'tui/figure_fit.c',
  'tui/history.c',
  'tui/plot_view.c',
  'tui/pins.c',
  'tui/plot.c',
  'tui/view_cmds.c',
  'tui/figure.c',
  'tui/panel.c',
  'tui/keys.c',
  'tui/keyseq.c',
  'tui/cmdline.c',
  'tui/pager.c',
  'tui/autosave.c',
  'tui/tui.c',
)

# For --version: `git describe` of the source tree, -dirty when it has uncommitted changes.
revision_h = vcs_tag(input : 'revision.h.in', output : 'revision.h', fallback : 'unknown',
  command : ['git', '-C', meson.project_source_root(), 'describe', '--always', '--dirty',
             '--abbrev=12'])

fingerbench_exe = executable('fingerbench',
  'main.c', 'headless.c', default_scene_c, revision_h, tui_sources, loop_source,
  include_directories : [inc, include_directories('.')],
  c_args : ['-DFB_VERSION="' + meson.project_version() + '"'],
  dependencies : [fb_dep, ncurses_dep, readline_dep, threads_dep],
  install : true)

subdir('doc')
