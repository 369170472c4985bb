unit_sources += files()
unit_sources += files(
  'test_eval_metrics.cpp',
  'test_wilcoxon.cpp',
  'test_eval_filter.cpp',
  'test_truth_csv.cpp',
  'test_cdf_plot.cpp',
  'test_eval_results.cpp',
)
