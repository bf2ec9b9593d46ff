# analysis: statistics, the study analysis and its report, from plain tables. Never
# includes stimuli/ or runner/. Figures are drawn with cairo.
add_library(facestudy_analysis
  stats/tests.cpp
  stats/binomial.cpp
  stats/glmm.cpp
  stats/glmm_laplace.cpp
  stats/clmm.cpp
  stats/lmm.cpp
  stats/subject_model.cpp
  stats/bradley_terry_glmm.cpp
  stats/bayes_factor.cpp
  stats/paired_comparison.cpp
  study/study_tables.cpp
  study/analysis_plan.cpp
  study/study_analysis.cpp
  study/condition_ranking.cpp
  study/pair_analysis.cpp
  study/study_correlations.cpp
  study/exclusions.cpp
  study/ratings.cpp
  study/rating_consistency.cpp
  study/rating_subjects.cpp
  study/rating_screening.cpp
  report/line_plot.cpp
  report/report_document.cpp
  report/figure6.cpp
  report/cairo_canvas.cpp
  report/ranking_report.cpp
  report/pair_report.cpp
  report/question_report.cpp
  report/exclusion_report.cpp
  report/model_check_report.cpp
  report/study_report.cpp
  report/mos_figure.cpp
  report/mushra_figure.cpp
  report/ratings_report.cpp
  report/ratings_json.cpp)
facestudy_include_root(facestudy_analysis analysis)
target_link_libraries(facestudy_analysis
  PUBLIC facestudy_common facestudy_formats Eigen3::Eigen Boost::boost
  PRIVATE facestudy_warnings PkgConfig::CAIRO nlohmann_json::nlohmann_json)
