model_sources = files(
  'model/error.c',
  'model/materials.c',
  'model/spring.c',
  'model/muscle.c',
  'model/schedule.c',
  'model/config.c',
  'model/finger.c',
  'model/summary.c',
  'model/sim.c',
  'lang/units.c',
  'lang/params.c',
)

fb_lib = static_library('fingerbench', model_sources,
  include_directories : inc,
  dependencies : [gsl_dep, m_dep])

fb_dep = declare_dependency(link_with : fb_lib, include_directories : inc,
  dependencies : [gsl_dep, m_dep])
