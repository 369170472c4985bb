# Sources of the evaluation metrics (lib/include/whycomb/eval_*.h).
whycomb_sources += files()
