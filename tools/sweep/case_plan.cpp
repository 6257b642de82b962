#include "tools/sweep/case_plan.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "tools/sweep/csv_fields.hpp"

namespace flexarm::sweep {
namespace {

[[noreturn]] void invalid(const std::string& message) { throw Error(ErrorCode::InvalidArgument, message); }

std::optional<double> finiteNumber(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// "C.V" and the text after '='.
std::pair<std::string, std::string> nameAndSpec(const std::string& option, const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    invalid(option + " '" + text + "': expected component.variable=...");
  const std::string name = trimmed(text.substr(0, equals));
  if (name.find('.') == std::string::npos)
    invalid(option + " '" + text + "': '" + name + "' is not component.variable");
  return {name, trimmed(text.substr(equals + 1))};
}

std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// A decimal literal as mantissa x 10^exponent ("5.8598e-4" is 58598 x 10^-8), so that a grid's
// values are the decimals a user writes (0.1, 0.2, 0.3), not the sums of binary steps
// (0.30000000000000004). nullopt beyond 18 digits.
struct Decimal {
  long long mantissa = 0;
  int exponent = 0;
};

std::optional<Decimal> parseDecimal(const std::string& text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  Decimal d;
  int digits = 0;
  bool any = false, point = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      any = true;
      if (d.mantissa == 0 && c == '0') {
        if (point) --d.exponent;
        continue;
      }
      if (++digits > 18) return std::nullopt;
      d.mantissa = d.mantissa * 10 + (c - '0');
      if (point) --d.exponent;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (!any) return std::nullopt;
  if (i < text.size()) {
    if (text[i] != 'e' && text[i] != 'E') return std::nullopt;
    char* end = nullptr;
    const long e = std::strtol(text.c_str() + i + 1, &end, 10);
    if (end != text.c_str() + text.size() || e < -300 || e > 300) return std::nullopt;
    d.exponent += static_cast<int>(e);
  }
  if (negative) d.mantissa = -d.mantissa;
  return d;
}

// m x 10^e as a plain decimal ("0.00058598", "12", "-0.3").
std::string decimalText(long long mantissa, int exponent) {
  const bool negative = mantissa < 0;
  std::string digits = std::to_string(negative ? -mantissa : mantissa);
  if (exponent >= 0) {
    if (mantissa != 0) digits.append(static_cast<std::size_t>(exponent), '0');
  } else {
    const std::size_t decimals = static_cast<std::size_t>(-exponent);
    if (digits.size() <= decimals) digits.insert(0, decimals - digits.size() + 1, '0');
    digits.insert(digits.size() - decimals, ".");
    while (digits.back() == '0') digits.pop_back();
    if (digits.back() == '.') digits.pop_back();
  }
  return negative && digits != "0" ? "-" + digits : digits;
}

// start + i step for i = 0 .. count-1, in decimal when both are decimals that fit, else in double.
std::vector<std::string> gridValues(const std::string& startText, const std::string& stepText, double start,
                                    double step, long count) {
  std::vector<std::string> values;
  const auto a = parseDecimal(startText), b = parseDecimal(stepText);
  if (a && b && std::abs(a->exponent - b->exponent) <= 18) {
    const int e = std::min(a->exponent, b->exponent);
    long long ma = a->mantissa, mb = b->mantissa;
    bool fits = true;
    for (int k = a->exponent; k > e && fits; --k) fits = !__builtin_mul_overflow(ma, 10LL, &ma);
    for (int k = b->exponent; k > e && fits; --k) fits = !__builtin_mul_overflow(mb, 10LL, &mb);
    long long last = 0;
    fits = fits && !__builtin_mul_overflow(mb, static_cast<long long>(count - 1), &last) &&
           !__builtin_add_overflow(ma, last, &last);
    if (fits) {
      for (long i = 0; i < count; ++i) values.push_back(decimalText(ma + mb * i, e));
      return values;
    }
  }
  for (long i = 0; i < count; ++i) values.push_back(shortestNumber(start + static_cast<double>(i) * step));
  return values;
}

}  // namespace

double unitUniform(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  const std::uint64_t bits = splitMix64(splitMix64(splitMix64(seed) ^ index) ^ stream);
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1), never 0 or 1
}

double standardNormal(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  const double u1 = unitUniform(seed, index, 2 * stream), u2 = unitUniform(seed, index, 2 * stream + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

GridAxis parseGridAxis(const std::string& text) {
  auto [name, spec] = nameAndSpec("--vary", text);
  GridAxis axis{name, {}};
  const std::size_t colon = spec.find(':');
  if (colon != std::string::npos) {
    const std::size_t second = spec.find(':', colon + 1);
    if (second == std::string::npos || spec.find(':', second + 1) != std::string::npos)
      invalid("--vary '" + text + "': expected start:step:stop");
    const std::string startText = trimmed(spec.substr(0, colon));
    const std::string stepText = trimmed(spec.substr(colon + 1, second - colon - 1));
    const auto start = finiteNumber(startText);
    const auto step = finiteNumber(stepText);
    const auto stop = finiteNumber(trimmed(spec.substr(second + 1)));
    if (!start || !step || !stop) invalid("--vary '" + text + "': start, step and stop must be finite numbers");
    if (!(*step > 0.0)) invalid("--vary '" + text + "': the step must be positive");
    if (*stop < *start) invalid("--vary '" + text + "': stop must not be below start");
    const double intervals = (*stop - *start) / *step;
    if (intervals > 1e7) invalid("--vary '" + text + "': more than 10^7 values");
    const long count = static_cast<long>(std::floor(intervals + 1e-9)) + 1;
    axis.values = gridValues(startText, stepText, *start, *step, count);
  } else {
    std::string value;
    std::istringstream list(spec);
    while (std::getline(list, value, ',')) {
      value = trimmed(value);
      if (value.empty()) invalid("--vary '" + text + "': an empty value in the list");
      axis.values.push_back(value);
    }
  }
  if (axis.values.empty()) invalid("--vary '" + text + "': no values");
  return axis;
}

Sampled parseSampled(const std::string& text) {
  auto [name, spec] = nameAndSpec("--sample", text);
  const std::size_t open = spec.find('(');
  if (open == std::string::npos || spec.back() != ')')
    invalid("--sample '" + text + "': expected uniform(a,b), normal(m,s) or lognormal(m,s)");
  const std::string kind = trimmed(spec.substr(0, open));
  const std::string arguments = spec.substr(open + 1, spec.size() - open - 2);
  const std::size_t comma = arguments.find(',');
  const auto a = finiteNumber(trimmed(arguments.substr(0, comma)));
  const auto b = comma == std::string::npos ? std::nullopt : finiteNumber(trimmed(arguments.substr(comma + 1)));
  if (!a || !b) invalid("--sample '" + text + "': two finite numbers expected in the parentheses");
  Sampled s{name, Distribution::Uniform, *a, *b};
  if (kind == "uniform") {
    if (!(*a < *b)) invalid("--sample '" + text + "': uniform(a,b) needs a < b");
  } else if (kind == "normal" || kind == "lognormal") {
    s.distribution = kind == "normal" ? Distribution::Normal : Distribution::LogNormal;
    if (!(*b > 0.0)) invalid("--sample '" + text + "': the standard deviation s must be positive");
  } else {
    invalid("--sample '" + text + "': unknown distribution '" + kind + "' (uniform, normal or lognormal)");
  }
  return s;
}

CasePlan::CasePlan(std::vector<std::string> fileParameters, std::vector<std::vector<std::string>> fileRows,
                   std::vector<GridAxis> grid, std::vector<Sampled> samples, long draws, std::uint64_t seed)
    : fileRows_(std::move(fileRows)), grid_(std::move(grid)), samples_(std::move(samples)), draws_(draws), seed_(seed) {
  parameters_ = std::move(fileParameters);
  for (const GridAxis& axis : grid_) parameters_.push_back(axis.parameter);
  for (const Sampled& s : samples_) parameters_.push_back(s.parameter);
  for (std::size_t i = 0; i < parameters_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (parameters_[i] == parameters_[j]) invalid("'" + parameters_[i] + "' is varied twice");
  if (samples_.empty()) draws_ = 1;
  if (draws_ < 1) invalid("--cases must be at least 1");
  for (const GridAxis& axis : grid_) gridCount_ *= static_cast<long>(axis.values.size());
  const long rows = parameters_.empty() || fileRows_.empty() ? 1 : static_cast<long>(fileRows_.size());
  const double total = static_cast<double>(rows) * static_cast<double>(gridCount_) * static_cast<double>(draws_);
  if (total > 1e9) invalid("the study has more than 10^9 cases");
  count_ = rows * gridCount_ * draws_;
}

std::vector<std::string> CasePlan::values(long index) const {
  std::vector<std::string> out;
  out.reserve(parameters_.size());
  const long rest = index / draws_;
  const long gridIndex = rest % gridCount_;
  const long row = rest / gridCount_;
  if (!fileRows_.empty()) out = fileRows_[static_cast<std::size_t>(row)];
  // The first axis varies slowest: decompose the grid index from the last axis.
  std::vector<std::string> gridValues(grid_.size());
  long g = gridIndex;
  for (std::size_t a = grid_.size(); a-- > 0;) {
    const long n = static_cast<long>(grid_[a].values.size());
    gridValues[a] = grid_[a].values[static_cast<std::size_t>(g % n)];
    g /= n;
  }
  out.insert(out.end(), gridValues.begin(), gridValues.end());
  for (std::size_t s = 0; s < samples_.size(); ++s) {
    const Sampled& p = samples_[s];
    // Keyed by the case's index, so a case's draw is the same in any worker and any shard.
    const auto key = static_cast<std::uint64_t>(index);
    double v = 0.0;
    switch (p.distribution) {
      case Distribution::Uniform: v = p.a + (p.b - p.a) * unitUniform(seed_, key, s); break;
      case Distribution::Normal: v = p.a + p.b * standardNormal(seed_, key, s); break;
      case Distribution::LogNormal: v = std::exp(p.a + p.b * standardNormal(seed_, key, s)); break;
    }
    out.push_back(shortestNumber(v));
  }
  return out;
}

std::string CasePlan::canonical() const {
  std::ostringstream s;
  s << "parameters";
  for (const auto& p : parameters_) s << '|' << p;
  s << "\nrows " << fileRows_.size();
  for (const auto& row : fileRows_) {
    for (const auto& v : row) s << '|' << v;
    s << '\n';
  }
  for (const GridAxis& axis : grid_) {
    s << "grid " << axis.parameter;
    for (const auto& v : axis.values) s << '|' << v;
    s << '\n';
  }
  for (const Sampled& p : samples_)
    s << "sample " << p.parameter << ' ' << static_cast<int>(p.distribution) << ' ' << shortestNumber(p.a) << ' '
      << shortestNumber(p.b) << '\n';
  s << "draws " << draws_ << " seed " << seed_ << '\n';
  return s.str();
}

CasesFile readCasesFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(ErrorCode::Io, "cannot read the cases file '" + file.string() + "'");
  CasesFile cases;
  std::string line;
  long lineNumber = 0;
  std::vector<std::size_t> keep;  // the header's columns that are parameters
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsvLine(line, file.string() + ": line " + std::to_string(lineNumber));
    if (cases.parameters.empty() && keep.empty()) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string name = trimmed(fields[c]);
        if (name == "case") continue;
        if (name.find('.') == std::string::npos)
          throw Error(ErrorCode::Parse, file.string() + ": line 1: column '" + name + "' is not component.variable");
        cases.parameters.push_back(name);
        keep.push_back(c);
      }
      if (cases.parameters.empty()) throw Error(ErrorCode::Parse, file.string() + ": line 1: no parameter columns");
      continue;
    }
    std::vector<std::string> row;
    for (const std::size_t c : keep) {
      if (c >= fields.size() || trimmed(fields[c]).empty())
        throw Error(ErrorCode::Parse, file.string() + ": line " + std::to_string(lineNumber) + ": no value for '" +
                                          cases.parameters[row.size()] + "'");
      row.push_back(trimmed(fields[c]));
    }
    cases.rows.push_back(std::move(row));
  }
  if (cases.parameters.empty()) throw Error(ErrorCode::Parse, file.string() + ": empty: expected a header line");
  if (cases.rows.empty()) throw Error(ErrorCode::Parse, file.string() + ": no cases after the header");
  return cases;
}

}  // namespace flexarm::sweep
