#include "sim_host/report/summary_json.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace twip::sim {

void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), res.ptr);
}

void append_json_string(std::string& out, const std::string& s) {
  out.push_back('"');
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(c);
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out.push_back(kHex[(c >> 4) & 0xf]);
      out.push_back(kHex[c & 0xf]);
    } else {
      out.push_back(c);
    }
  }
  out.push_back('"');
}

std::string summary_json(const std::vector<RunMetrics>& runs) {
  std::string out = "{\"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunMetrics& m = runs[i];
    out += i == 0 ? "\n  {" : ",\n  {";
    out += "\"scenario\": ";
    append_json_string(out, m.scenario);
    out += ", \"controller\": ";
    append_json_string(out, m.controller);
    out += ", \"fell\": ";
    out += m.fell ? "true" : "false";
    const std::array<std::pair<const char*, double>, 11> fields{{
        {"duration_s", m.duration_s},
        {"rms_pos_err_m", m.rms_pos_err_m},
        {"max_pos_err_m", m.max_pos_err_m},
        {"rms_vel_err_mps", m.rms_vel_err_mps},
        {"max_vel_err_mps", m.max_vel_err_mps},
        {"max_abs_tilt_rad", m.max_abs_tilt_rad},
        {"rms_torque_nm", m.rms_torque_nm},
        {"torque_tv_nmps", m.torque_tv_nmps},
        {"sat_fraction", m.sat_fraction},
        {"rms_slope_err_rad", m.rms_slope_err_rad},
        {"window_s", m.window_s},
    }};
    for (const auto& [key, v] : fields) {
      out += ", \"";
      out += key;
      out += "\": ";
      const std::string_view k = key;
      if (m.window_s == 0.0 && k != "duration_s" && k != "max_abs_tilt_rad" && k != "window_s") {
        out += "null";  // not measured: the run ended inside the start window
      } else if (!std::isfinite(v)) {
        throw std::runtime_error("summary.json: " + m.scenario + "/" + m.controller + ": metric " + key +
                                 " is not finite; a diverged run is not a result (not written)");
      } else {
        append_json_number(out, v);
      }
    }
    out += ", \"ran_away\": ";
    out += m.ran_away ? "true" : "false";
    out += ", \"left_ground\": ";
    out += m.left_ground ? "true" : "false";
    out += ", \"stopped\": ";
    out += m.stopped ? "true" : "false";
    out += ", \"slope_hold_max_s\": ";
    append_json_number(out, m.slope_hold_max_s);
    out += ", \"slope_settle_max_s\": ";
    append_json_number(out, m.slope_settle_max_s);  // null: not piecewise ground
    out += "}";
  }
  out += runs.empty() ? "]}\n" : "\n]}\n";
  return out;
}

void write_summary_json(const std::string& path, const std::vector<RunMetrics>& runs) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << summary_json(runs);
  f.close();
  if (!f) throw std::runtime_error(path + ": write failed");
}

}  // namespace twip::sim
