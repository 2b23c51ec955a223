fuzz_targets = ['units', 'line', 'scene', 'samples', 'csv']

# Every build replays the seed corpus (and every crash once found, kept here) through the
# targets as plain programs: that is how a fuzzing find stays a regular test.
foreach name : fuzz_targets
  replay = executable('replay_' + name,
    'fuzz_' + name + '.c', 'fuzz_common.c', 'replay_main.c',
    dependencies : [fb_dep])
  test('fuzz_replay_' + name, replay, args : [meson.current_source_dir() / name],
    timeout : 120)
endforeach

if get_option('fuzz')
  fuzz_flags = ['-fsanitize=fuzzer,address,undefined', '-fno-sanitize-recover=all', '-g']
  foreach name : fuzz_targets
    executable('fuzz_' + name,
      'fuzz_' + name + '.c', 'fuzz_common.c', library_sources,
      include_directories : inc,
      c_args : fuzz_flags, link_args : fuzz_flags,
      dependencies : [gsl_dep, m_dep, threads_dep])
  endforeach
endif
