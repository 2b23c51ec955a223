bench_model = executable('bench_model', 'bench_model.c', dependencies : [fb_dep])
benchmark('model', bench_model, args : ['51'], timeout : 600)
