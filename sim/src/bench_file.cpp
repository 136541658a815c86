#include "sim/bench_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <ostream>
#include <set>
#include <sstream>

#include "bicopter/output/text.hpp"
#include "sim/config_fields.hpp"
#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"

namespace sim {

namespace {

// 64-bit FNV-1a: cheap, stable across platforms; it tells two files apart, it is no signature.
std::string content_hash(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char ch : bytes) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex;
}

std::string table_list() {
  std::string s = "[bench]";
  for (const std::string& t : bench_tables()) s += ", [" + t + "]";
  return s;
}

class BenchLoader {
 public:
  BenchLoader(SimConfig& c, BenchInfo& info, const std::string& file)
      : config_(c),
        reader_(file),
        header_{string_field("name", info.name), string_field("description", info.description)} {
    for (Field& f : config_fields(c)) {
      if (!is_bench_key(f.key)) continue;
      known_.push_back(f.key);
      fields_.push_back(std::move(f));
    }
  }

  void load(const toml::table& root) {
    for (auto&& [k, node] : root) {
      const std::string table(k.str());
      const bool bench_table = table == "bench" || is_bench_key(table);
      const auto* t = node.as_table();
      if (bench_table && t == nullptr) {
        reader_.error(node, table + ": expected a table ([" + table + "])");
      } else if (table == "bench") {
        load_header(*t);
      } else if (bench_table) {
        for (auto&& [fk, value] : *t) {
          const std::string key = table + "." + std::string(fk.str());
          if (!reader_.set(fields_, key, value, "")) rejected_.insert(key);
        }
      } else {
        refuse(node, table);
      }
    }
    const toml::table* header = root["bench"].as_table();
    for (const Field& f : header_) {
      if (header == nullptr || header->get(f.key) == nullptr)
        reader_.error({reader_.file(), 1, 1}, "missing bench." + f.key + " (a string in [bench])");
    }
  }

  /// Range checks of the bench keys, at the places the file set them.
  void check() {
    Issues bench_issues;
    for (const Issue& i : validate(config_))
      if (is_bench_key(i.key) && rejected_.count(i.key) == 0) bench_issues.push_back(i);
    report_issues(reader_.diagnostics(), bench_issues, reader_.places(), reader_.file());
    reader_.throw_if_any();
  }

  const KeyPlaces& places() const { return reader_.places(); }

 private:
  void load_header(const toml::table& t) {
    for (auto&& [k, value] : t)
      reader_.set(header_, std::string(k.str()), value, "[bench]", "bench.");
  }

  // Every value outside the bench's tables is an error at its own line: a scenario sets it.
  void refuse(const toml::node& node, const std::string& key) {
    if (const auto* t = node.as_table(); t != nullptr && !t->empty()) {
      for (auto&& [k, sub] : *t) refuse(sub, key + "." + std::string(k.str()));
      return;
    }
    if (!reader_.has_room()) {  // past the cap, no message is printed: compose none
      reader_.error(node, {});
      return;
    }
    reader_.error(node, "'" + key + "' is not a bench key: a bench file sets only " + table_list() +
                            "; a scenario file sets the rest" + did_you_mean(key, known_));
  }

  SimConfig& config_;
  TomlReader reader_;
  Fields header_;
  Fields fields_;
  std::vector<std::string> known_;
  std::set<std::string> rejected_;  // keys whose value had the wrong type
};

BenchInfo load_parsed(const std::string& name, const std::function<toml::table()>& parse,
                      SimConfig& config, KeyPlaces* places) {
  BenchInfo info;
  info.name.clear();
  info.description.clear();
  const toml::table root = parse();
  BenchLoader loader(config, info, name);
  loader.load(root);
  loader.check();
  if (places != nullptr) {
    for (const auto& [key, at] : loader.places()) (*places)[key] = at;
  }
  return info;
}

// A field's value as TOML text.
std::string toml_value(const nlohmann::json& v) {
  if (v.is_number_float()) return exact_number(v.get<double>());
  if (v.is_string()) {
    std::ostringstream out;
    out << toml::value<std::string>(v.get<std::string>());
    return out.str();
  }
  return v.dump();  // integers and booleans read the same in TOML
}

}  // namespace

BenchInfo load_bench(const std::string& path, SimConfig& config, KeyPlaces* places) {
  std::string bytes;
  BenchInfo info = load_parsed(
      path, [&] { return parse_toml_file(path, "bench file", &bytes); }, config, places);
  info.file = path;
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  info.resolved = ec ? path : absolute.lexically_normal().string();
  info.content_hash = content_hash(bytes);
  return info;
}

BenchInfo load_bench_text(const std::string& text, const std::string& name, SimConfig& config,
                          KeyPlaces* places) {
  BenchInfo info = load_parsed(
      name, [&] { return parse_toml_text(text, name); }, config, places);
  info.file = name;
  info.content_hash = content_hash(text);
  return info;
}

void write_bench(const SimConfig& config, const BenchText& text, std::ostream& out) {
  SimConfig c = config;  // fields bind to a mutable config; read from a copy
  for (const std::string& line : text.header)
    out << (line.empty() ? "#" : "# " + bicopter::output::one_line(line)) << "\n";
  if (!text.header.empty()) out << "\n";
  out << "[bench]\nname = " << toml_value(text.name)
      << "\ndescription = " << toml_value(text.description) << "\n";
  std::string table;
  for (const Field& f : config_fields(c)) {
    if (!is_bench_key(f.key)) continue;
    const auto dot = f.key.find('.');
    if (f.key.substr(0, dot) != table) {
      table = f.key.substr(0, dot);
      out << "\n[" << table << "]\n";
    }
    std::string line = f.key.substr(dot + 1) + " = " + toml_value(f.get());
    if (const auto s = text.sources.find(f.key); s != text.sources.end()) {
      line.resize(std::max<std::size_t>(line.size() + 1, 44), ' ');
      line += "# " + bicopter::output::one_line(s->second);
    }
    out << line << "\n";
  }
}

nlohmann::json bench_json(const BenchInfo& b) {
  auto or_null = [](const std::string& s) -> nlohmann::json {
    if (s.empty()) return nullptr;
    return s;
  };
  return {{"name", b.name},
          {"description", b.description},
          {"file", or_null(b.file)},
          {"resolved", or_null(b.resolved)},
          {"content_hash", or_null(b.content_hash)}};
}

}  // namespace sim
