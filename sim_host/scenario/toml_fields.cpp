#include "sim_host/scenario/toml_fields.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim_host/scenario/scenario_error.hpp"

namespace twip::sim {

namespace {

const char* type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string expected(const char* what, const toml::node& got) {
  return std::string("expected ") + what + ", got " + type_name(got.type());
}

}  // namespace

std::string read_input_file(const std::string& path, std::string_view what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ScenarioError(path + ": cannot open " + std::string(what) + " file (no such file)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.is_open()) throw ScenarioError(path + ": cannot read " + std::string(what) + " file");
  return text.str();
}

toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file + ":" + std::to_string(e.source().begin.line) +
                        ": malformed TOML: " + std::string(e.description()));
  }
}

void fail_at(const std::string& file, const toml::node* at, std::string_view key, std::string_view reason) {
  const uint32_t line = at ? at->source().begin.line : 0;
  throw ScenarioError(file + ":" + std::to_string(line == 0 ? 1 : line) + ": key '" + std::string(key) +
                      "': " + std::string(reason));
}

double number_value(const std::string& file, const toml::node& node, std::string_view key, Bound bound) {
  double v = 0.0;
  if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    v = f->get();
  } else {
    fail_at(file, &node, key, expected("a number", node));
  }
  if (!std::isfinite(v)) fail_at(file, &node, key, "must be finite");
  if (bound == Bound::kPositive && !(v > 0.0)) fail_at(file, &node, key, "must be positive");
  if (bound == Bound::kNonNegative && !(v >= 0.0)) fail_at(file, &node, key, "must not be negative");
  return v;
}

TomlFields::TomlFields(const std::string& file, std::string path, const toml::table& table)
    : file_(file), path_(std::move(path)), table_(table) {}

std::string TomlFields::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlFields::fail(std::string_view key, std::string_view reason) const {
  const toml::node* at = node(key);
  fail_at(file_, at ? at : &table_, key_path(key), reason);
}

const toml::node* TomlFields::node(std::string_view key) const { return table_.get(key); }

const toml::node* TomlFields::take(std::string_view key, bool required) {
  read_.emplace(key);
  const toml::node* n = table_.get(key);
  if (!n && required) fail_at(file_, &table_, key_path(key), "missing");
  return n;
}

double TomlFields::number(std::string_view key, Bound bound) {
  return number_value(file_, *take(key, true), key_path(key), bound);
}

std::optional<double> TomlFields::optional_number(std::string_view key, Bound bound) {
  const toml::node* n = take(key, false);
  if (!n) return std::nullopt;
  return number_value(file_, *n, key_path(key), bound);
}

int64_t TomlFields::integer(std::string_view key, int64_t lo, int64_t hi) {
  const toml::node* n = take(key, true);
  const auto* i = n->as_integer();
  if (!i) fail_at(file_, n, key_path(key), expected("an integer", *n));
  if (i->get() < lo || i->get() > hi)
    fail_at(file_, n, key_path(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return i->get();
}

std::optional<int64_t> TomlFields::optional_integer(std::string_view key, int64_t lo, int64_t hi) {
  if (!table_.get(key)) {
    read_.emplace(key);
    return std::nullopt;
  }
  return integer(key, lo, hi);
}

std::string TomlFields::string(std::string_view key) {
  const toml::node* n = take(key, true);
  const auto* s = n->as_string();
  if (!s) fail_at(file_, n, key_path(key), expected("a string", *n));
  return s->get();
}

std::optional<bool> TomlFields::optional_bool(std::string_view key) {
  const toml::node* n = take(key, false);
  if (!n) return std::nullopt;
  const auto* b = n->as_boolean();
  if (!b) fail_at(file_, n, key_path(key), expected("a boolean", *n));
  return b->get();
}

std::optional<std::string> TomlFields::optional_string(std::string_view key) {
  if (!table_.get(key)) {
    read_.emplace(key);
    return std::nullopt;
  }
  return string(key);
}

const toml::array& TomlFields::array(std::string_view key) {
  const toml::node* n = take(key, true);
  const auto* a = n->as_array();
  if (!a) fail_at(file_, n, key_path(key), expected("an array", *n));
  return *a;
}

const toml::array* TomlFields::optional_array(std::string_view key) {
  if (!table_.get(key)) {
    read_.emplace(key);
    return nullptr;
  }
  return &array(key);
}

const toml::table& TomlFields::table(std::string_view key) {
  const toml::node* n = take(key, true);
  const auto* t = n->as_table();
  if (!t) fail_at(file_, n, key_path(key), expected("a table", *n));
  return *t;
}

const toml::table* TomlFields::optional_table(std::string_view key) {
  if (!table_.get(key)) {
    read_.emplace(key);
    return nullptr;
  }
  return &table(key);
}

void TomlFields::reject_unknown(std::string_view hint) const {
  for (auto&& [k, v] : table_) {
    if (read_.count(k.str()) == 0) {
      std::string reason = "unknown key";
      if (!hint.empty()) reason += " (" + std::string(path_.empty() ? "the file" : "[" + path_ + "]") +
                                   " takes " + std::string(hint) + ")";
      fail_at(file_, &v, key_path(k.str()), reason);
    }
  }
}

}  // namespace twip::sim
