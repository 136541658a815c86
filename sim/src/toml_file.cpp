#include "sim/toml_file.hpp"

#include "bicopter/input_file.hpp"

namespace sim {

toml::table parse_toml_text(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError({{{name, static_cast<long>(b.line), static_cast<long>(b.column)},
                       "malformed TOML: " + std::string(e.description())}});
  }
}

toml::table parse_toml_file(const std::string& path, const std::string& what) {
  std::string text;
  const std::string why = bicopter::read_input_file(path, text);
  if (!why.empty()) throw InputError({{{path, 1, 1}, "cannot open " + what + ": " + why}});
  return parse_toml_text(text, path);
}

}  // namespace sim
