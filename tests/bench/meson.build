bench_model = executable('bench_model', 'bench_model.c', dependencies : [fb_dep])
benchmark('model', bench_model, args : ['51'], timeout : 600)
bench_sweep = executable('bench_sweep', 'bench_sweep.c', dependencies : [fb_dep])
benchmark('sweep', bench_sweep, args : ['3'], timeout : 600)
bench_accuracy = executable('bench_accuracy', 'bench_accuracy.c', dependencies : [fb_dep])
benchmark('accuracy', bench_accuracy,
  args : ['21', meson.project_source_root() / 'scenes'], timeout : 600)
util_dep = cc.find_library('util')
bench_terminal = executable('bench_terminal', 'bench_terminal.c', dependencies : [fb_dep, util_dep])
benchmark('terminal', bench_terminal, args : [fingerbench_exe, '10'], timeout : 600)
bench_process = executable('bench_process', 'bench_process.c', dependencies : [fb_dep])
benchmark('process', bench_process,
  args : [fingerbench_exe, '101', meson.project_source_root() / 'scenes' / 'default.scene'],
  timeout : 600)
bench_agenda = executable('bench_agenda', 'bench_agenda.c', dependencies : [fb_dep])
benchmark('agenda', bench_agenda, args : ['50000', '5'], timeout : 600)
bench_edges = executable('bench_edges', 'bench_edges.c', dependencies : [fb_dep])
benchmark('edges', bench_edges, args : ['5'], timeout : 600)
