# tcc/: offline analysis. Owns the instance-record format. Sees the public headers and
# core only; never links the runtime.
# the report page's stylesheet and script, embedded as C strings (report_html.c)
report_assets = custom_target('report_html_assets',
  input : ['embed_text.py', 'report_html.css', 'report_html.js'],
  output : 'report_html_assets.h',
  command : [python3, '@INPUT0@', '@OUTPUT@', 'rtf_report_css=@INPUT1@', 'rtf_report_js=@INPUT2@'])
tcc_sources = files('record.c', 'record_csv.c', 'record_sort.c', 'stats_all.c', 'tcc.c', 'fit.c',
  'report.c', 'plot.c', 'report_html.c', 'pwcet.c', 'why.c', 'chains.c')
tcc_extra_deps = []
if have_ktrace
  # why.c reads kernel/trace.dat; the libraries' headers only: their functions are
  # trampolines that load them when first called (tracecmd_lazy.c)
  tcc_sources += files('tracecmd_lazy.c')
  tcc_extra_deps += [tracecmd_dep.partial_dependency(compile_args : true, includes : true),
                     traceevent_dep.partial_dependency(compile_args : true, includes : true)]
endif
if have_bt2
  # libbabeltrace2's headers only: its functions are trampolines that load it when
  # first called (bt2_lazy.c), so rtframe has no DT_NEEDED on it
  tcc_sources += files('trace_reader.c', 'ctf_direct.c', 'bt2_lazy.c')
  tcc_extra_deps += [bt2_dep.partial_dependency(compile_args : true, includes : true)]
endif
tcc_lib = static_library('rtf_tcc', tcc_sources, report_assets,
  include_directories : ground_inc + [tcc_inc],
  dependencies : [m_dep, tcc_extra_deps])
tcc_dep = declare_dependency(link_whole : tcc_lib, include_directories : [tcc_inc],
  dependencies : [core_dep, m_dep, tcc_extra_deps])
