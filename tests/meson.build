cmocka_dep = dependency('cmocka')

helpers = static_library('testhelpers', 'helpers.c',
  dependencies : [fb_dep, cmocka_dep])

unit_tests = ['muscle', 'spring', 'finger']
foreach name : unit_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
    link_with : helpers, dependencies : [fb_dep, cmocka_dep])
  test(name, exe, timeout : 120)
endforeach
