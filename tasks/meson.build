# tasks/: one file per task kind behind struct rtf_task_kind (rtf_task.h).
tasks_sources = files('registry.c', 'quadrotor.c')
tasks_sources += files('load.c', 'controller.c')  # load and controller kinds
tasks_lib = static_library('rtf_tasks', tasks_sources,
  include_directories : [inc, config_inc, model_inc],
  dependencies : [cyaml_dep, m_dep, openmp_dep])
tasks_dep = declare_dependency(link_whole : tasks_lib, include_directories : [inc, config_inc],
  dependencies : [core_dep, model_dep, cyaml_dep, m_dep, openmp_dep])
plugin_headers += files('rtf_task.h', 'rtf_chan.h', 'rtf_quad_link.h')
