# What the commands print: the text tables and JSON of every stage's summary. Stages
# return summaries and never print; the CLI prints through these.
hoikit_library(report LAYER 8
  SOURCES sync_report.cc hands_report.cc range_report.cc eval_report.cc
  DEPS pipeline
  EXTERNAL nlohmann_json::nlohmann_json)
