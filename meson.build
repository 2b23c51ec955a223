project('fingerbench', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=0.63',
  default_options : ['c_std=c11', 'warning_level=3', 'buildtype=release', 'b_lto=true',
    # GSL, ncursesw and readline linked in: loading them costs a headless run about 1.5 ms of
    # its 8.5 (README, Performance). -Dprefer_static=false links them as shared libraries.
    'prefer_static=true'])

cc = meson.get_compiler('c')
add_project_arguments('-D_DEFAULT_SOURCE', language : 'c')

# Found here, before any target needs them, so that a missing -dev package
# fails the setup step with its name rather than a later link error.
gsl_dep = dependency('gsl')
ncurses_dep = dependency('ncursesw')
readline_dep = dependency('readline')
threads_dep = dependency('threads')
m_dep = cc.find_library('m', required : false)

inc = include_directories('include')

subdir('src')
subdir('tests')
