# schedulers/: one file per policy behind struct rtf_sched_ops (rtf_sched.h), the
# shared schedulability math and the discrete-event simulator.
# Linked whole so every built-in table is in the binary and plugins can see rtf_*.
sched_sources = files('registry.c', 'fixed_prio.c', 'rm.c', 'dm.c', 'edf.c', 'fifo.c', 'nice.c',
  'other.c')
analysis_sources = files('analysis.c', 'taskgen.c')
sim_sources = files('sim.c', 'llf.c')
sched_lib = static_library('rtf_sched', sched_sources + analysis_sources + sim_sources,
  include_directories : [inc, config_inc],
  dependencies : [m_dep, openmp_dep])
sched_dep = declare_dependency(link_whole : sched_lib, include_directories : [inc, config_inc],
  dependencies : [core_dep, tcc_dep, m_dep, openmp_dep])
plugin_headers += files('rtf_sched.h', 'rtf_sched_os.h')
