// fld.cpp — FLD reader and value formatting (fuzzylite's dataset format; interop/README.md).
#include "bicopter/interop/fld.hpp"

#include <cmath>
#include <cstdio>

#include "text.hpp"

namespace bicopter::interop {

Expected<FldData> read_fld(const std::string& text, const std::string& file,
                           std::size_t min_columns) {
  if (auto bad = detail::check_text(text, file)) return Expected<FldData>::fail(*bad);
  FldData data;
  bool first = true;
  for (const auto& l : detail::split_lines(text)) {
    const std::string t = detail::trim(l.text);
    if (!t.empty() && t[0] == '#') continue;
    if (t.empty()) {
      data.rows.push_back({{}, l.number});
      continue;
    }
    const auto toks = detail::tokenize(l.text);
    FldRow row;
    row.line = l.number;
    bool numeric = true;
    std::size_t bad_index = 0;
    for (std::size_t i = 0; i < toks.size(); ++i) {
      double v = 0;
      if (!parse_number(toks[i].text, v)) {
        numeric = false;
        bad_index = i;
        break;
      }
      row.values.push_back(v);
    }
    if (first && !numeric) {
      for (const auto& tk : toks) data.header.push_back(tk.text);
      if (data.header.size() < min_columns) {
        return Expected<FldData>::fail({{file, l.number, 1},
                                        "header names " + std::to_string(data.header.size()) +
                                            " variables, the model has " +
                                            std::to_string(min_columns) + " inputs"});
      }
      first = false;
      continue;
    }
    first = false;
    if (!numeric) {
      return Expected<FldData>::fail({{file, l.number, toks[bad_index].column},
                                      "invalid number '" + toks[bad_index].text + "'"});
    }
    if (row.values.size() < min_columns) {
      return Expected<FldData>::fail({{file, l.number, static_cast<int>(l.text.size()) + 1},
                                      "row has " + std::to_string(row.values.size()) +
                                          " values, expected at least " +
                                          std::to_string(min_columns) + " (one per input)"});
    }
    data.rows.push_back(std::move(row));
  }
  Expected<FldData> out;
  out.value = std::move(data);
  return out;
}

std::string format_fld_value(double x, int decimals) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

}  // namespace bicopter::interop
