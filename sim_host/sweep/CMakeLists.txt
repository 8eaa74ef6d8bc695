# The robustness sweep (twip-sim sweep): sweep files, random cases, the parallel run, outputs.
target_sources(twip_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/perturbation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep_spec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep_summary.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep_outputs.cpp
)
