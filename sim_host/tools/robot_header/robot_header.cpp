#include "sim_host/tools/robot_header/robot_header.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "firmware/config/param_table.hpp"

namespace twip::sim {

namespace {

// The shortest decimal that reads back as `v` (6.62f, not 6.61999989f), as a float literal.
std::string shortest_literal(float v) {
  char buf[40];
  for (int digits = 6; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::string(buf) + "f";
}

}  // namespace

std::string robot_header_text(const RobotFile& file, const std::string& source) {
  std::array<float, config::kParamCount> values{};
  config::to_values(file.config, values);
  std::ostringstream out;
  out << "#pragma once\n"
      << "// Generated from " << source << " by twip-robot-header: do not edit. Regenerate with\n"
      << "//   build/host/sim_host/tools/robot_header/twip-robot-header " << source << " --out FILE.hpp\n"
      << "// (README.md, \"Bring up your own robot\"). Gains: "
      << (file.lqr_given ? "LQR as given" : "LQR derived by CARE") << ", "
      << (file.surface_given ? "sliding surface as given" : "sliding surface designed for the robot") << ".\n\n"
      << "#include <array>\n#include <cstdint>\n\n#include \"firmware/config/param_table.hpp\"\n\n"
      << "namespace twip::compiled_robot {\n\n";
  char schema[16];
  std::snprintf(schema, sizeof schema, "0x%04X", config::table_schema());
  out << "inline constexpr const char* kSource = \"" << source << "\";\n"
      << "inline constexpr uint16_t kSchema = " << schema << ";  // config::table_schema() it was made for\n\n"
      << "// One value per parameter table row, in table order (param_table.hpp).\n"
      << "inline constexpr std::array<float, config::kParamCount> kValues = {\n";
  std::size_t i = 0;
  for (const config::ParamField& f : config::param_fields()) {
    std::string literal = shortest_literal(values[i++]);
    if (literal.find_first_of(".e") == std::string::npos) literal.insert(literal.size() - 1, ".0");
    out << "    " << literal << ",  // " << f.name << " (" << f.unit << ")\n";
  }
  out << "};\n\n}  // namespace twip::compiled_robot\n";
  return out.str();
}

std::string parameter_table_markdown() {
  const config::FirmwareConfig defaults;
  std::ostringstream out;
  out << "| field | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const config::ParamField& f : config::param_fields()) {
    const float v = f.get(defaults);
    std::string value = shortest_literal(v);
    value.pop_back();  // no "f"
    std::string_view choice;
    if (config::choice_name(f, v, choice)) value = std::string(1, '"').append(choice).append(1, '"');
    std::string range;
    if (f.type == config::FieldType::kSign) {
      range = "-1 or +1";
    } else if (f.type == config::FieldType::kChoice) {
      range = std::string(f.choices);
    } else {
      std::string lo = shortest_literal(f.min), hi = shortest_literal(f.max);
      lo.pop_back();
      hi.pop_back();
      range = lo + " .. " + hi + (f.type == config::FieldType::kInteger ? " (whole)" : "");
    }
    const std::string_view name(f.name);
    const std::size_t dot = name.rfind('.');
    out << "| `[" << name.substr(0, dot) << "] " << name.substr(dot + 1) << "` | " << f.unit << " | " << range
        << " | " << value << " | " << f.meaning << " |\n";
  }
  return out.str();
}

}  // namespace twip::sim
