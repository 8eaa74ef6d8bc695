# twip-robot-header: a robot file -> the header a board or PIL image is built with.
add_library(twip_robot_header STATIC robot_header.cpp)
target_link_libraries(twip_robot_header PUBLIC twip_sim)
twip_warnings(twip_robot_header)

add_executable(twip-robot-header main.cpp)
target_link_libraries(twip-robot-header PRIVATE twip_robot_header)
twip_warnings(twip-robot-header)

# The checked-in header for the default robot is regenerated on request only (a build never
# rewrites sources); tests/config fails when it is stale.
add_custom_target(wip_bot_header
  COMMAND twip-robot-header ${PROJECT_SOURCE_DIR}/robots/wip-bot.toml --source robots/wip-bot.toml
          --out ${PROJECT_SOURCE_DIR}/firmware/config/generated/wip_bot.hpp
  DEPENDS twip-robot-header
  COMMENT "Regenerating firmware/config/generated/wip_bot.hpp from robots/wip-bot.toml"
  VERBATIM)
