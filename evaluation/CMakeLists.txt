# Batch comparison campaigns: problem lists, the campaign folder (resume, shards, merge),
# progress display and reports. Knows no planner: pipelines are plugged in (cli/).
shopchimp_library(sc_evaluation
  campaign.cpp
  campaign_file.cpp
  pipeline.cpp
  plots.cpp
  problem_set.cpp
  progress.cpp
  report.cpp
  result_record.cpp
)
target_link_libraries(sc_evaluation PUBLIC sc_plan sc_support fmt::fmt)
