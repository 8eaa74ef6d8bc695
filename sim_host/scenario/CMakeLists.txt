target_sources(twip_scenario PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/controller_choice.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/physical_envelope.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/toml_fields.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/terrain_section.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fault_section.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parameter_sections.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robot_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_timeline.cpp
)
