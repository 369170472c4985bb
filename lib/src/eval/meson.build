# Sources of the evaluation metrics (lib/include/whycomb/eval_*.h).
whycomb_sources += files()
whycomb_sources += files(
  'metrics.cpp',
  'wilcoxon.cpp',
  'filter_tally.cpp',
  'results.cpp',
  'tables.cpp',
  'report.cpp',
)
