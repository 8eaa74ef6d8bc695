target_sources(twip_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/run_log.cpp)  # the run-log format twip-fw writes too
target_sources(twip_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/metrics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/summary_json.cpp
)
target_sources(twip_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/comparison_table.cpp)
target_sources(twip_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study_reading.cpp)
