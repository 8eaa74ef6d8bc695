#include "platform/linux/param/param_text.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include <toml++/toml.h>

namespace twip::platform {

namespace {

using config::FieldType;
using config::ParamField;

std::string shortest(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A TOML float needs a point or an exponent ("19" would be an integer).
std::string toml_float(float v) {
  std::string s = shortest(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string section_of(std::string_view name) {
  const size_t dot = name.rfind('.');
  return std::string(name.substr(0, dot == std::string_view::npos ? 0 : dot));
}

std::string key_of(std::string_view name) {
  const size_t dot = name.rfind('.');
  return std::string(dot == std::string_view::npos ? name : name.substr(dot + 1));
}

[[noreturn]] void fail(const std::string& path, const toml::source_region& where, const std::string& name,
                       const std::string& why) {
  std::ostringstream s;
  s << path;
  if (where.begin.line > 0) s << ":" << where.begin.line;
  s << ": key '" << name << "': " << why;
  throw ParamFileError(s.str());
}

void walk(const toml::table& t, const std::string& prefix, const std::string& path, std::vector<FieldValue>& out) {
  for (const auto& [k, node] : t) {
    const std::string name = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) {
      walk(*sub, name, path, out);
      continue;
    }
    const int index = config::field_index(name);
    if (index < 0) fail(path, node.source(), name, "no such parameter (twip-param list names them)");
    const ParamField& f = config::param_fields()[static_cast<size_t>(index)];
    float v = 0.0f;
    if (f.type == FieldType::kChoice) {
      const auto s = node.value<std::string>();
      if (!s || !config::choice_value(f, *s, v))
        fail(path, node.source(), name, std::string("must be one of \"").append(f.choices) + "\" (a quoted name)");
    } else if (node.is_integer()) {
      v = static_cast<float>(*node.value<int64_t>());
    } else if (node.is_floating_point()) {
      if (f.type != FieldType::kReal) fail(path, node.source(), name, "must be a whole number");
      v = static_cast<float>(*node.value<double>());
    } else {
      fail(path, node.source(), name, "must be a number");
    }
    const config::SetResult r = config::check_field(f, v);
    if (r != config::SetResult::kOk) {
      std::ostringstream why;
      why << config::to_string(r) << " [" << shortest(f.min) << ", " << shortest(f.max) << "] " << f.unit;
      fail(path, node.source(), name, why.str());
    }
    for (const FieldValue& seen : out)
      if (seen.index == index) fail(path, node.source(), name, "given twice");
    out.push_back({index, v});
  }
}

}  // namespace

std::string format_value(const ParamField& f, float value) {
  std::string_view name;
  if (f.type == FieldType::kChoice && config::choice_name(f, value, name)) return std::string(name);
  if (f.type != FieldType::kReal && value == std::nearbyint(value) && std::fabs(value) < 16777216.0f)
    return std::to_string(static_cast<long>(value));
  return shortest(value);
}

bool parse_value(const ParamField& f, std::string_view text, float& value) {
  if (f.type == FieldType::kChoice && config::choice_value(f, text, value)) return true;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // "+1" for a sign
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  return r.ec == std::errc{} && r.ptr == text.data() + text.size() && !text.empty();
}

std::string dump_toml(std::span<const float> values, uint16_t schema) {
  const auto fields = config::param_fields();
  std::vector<std::string> order;
  std::map<std::string, std::vector<size_t>> rows;
  for (size_t i = 0; i < fields.size() && i < values.size(); ++i) {
    const std::string sec = section_of(fields[i].name);
    if (rows.find(sec) == rows.end()) order.push_back(sec);
    rows[sec].push_back(i);
  }
  char head[96];
  std::snprintf(head, sizeof head, "# twip-param dump: %zu parameters, table schema 0x%04X\n", fields.size(),
                static_cast<unsigned>(schema));
  std::ostringstream s;
  s << head;
  for (const std::string& sec : order) {
    s << "\n[" << sec << "]\n";
    for (const size_t i : rows[sec]) {
      const ParamField& f = fields[i];
      s << key_of(f.name) << " = ";
      if (f.type == FieldType::kChoice) {
        s << '"' << format_value(f, values[i]) << '"';
      } else if (f.type == FieldType::kReal) {
        s << toml_float(values[i]);
      } else {
        s << format_value(f, values[i]);
      }
      s << "  # " << f.unit << ", " << f.meaning << "\n";
    }
  }
  return s.str();
}

std::vector<FieldValue> read_toml(const std::string& text, const std::string& path) {
  toml::table t;
  try {
    t = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ": malformed TOML: " << e.description();
    throw ParamFileError(s.str());
  }
  std::vector<FieldValue> out;
  walk(t, "", path, out);
  return out;
}

}  // namespace twip::platform
