// worlds/README.md's tables of the random mechanism ranges, checked against worlds/random_mechanisms.yaml
// (every value) and against the reader's checks (every field's valid interval): an edit of the README
// or of the file alone fails.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ajar/scenario/random_mechanism_ranges.h"
#include "test_text.h"
#include "test_worlds.h"

namespace ajar::scenario {
namespace {

using test_support::ReplaceFirst;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
std::string Readme() { return ReadText(sim::testing::SourcePath("worlds/README.md")); }
std::string ShippedFile() { return ReadText(sim::testing::SourcePath("worlds/random_mechanisms.yaml")); }

std::string Trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

// A number as the README writes it: decimal, or a power of ten "10^k". nullopt for anything else.
std::optional<double> Number(const std::string& text) {
  if (text.rfind("10^", 0) == 0) {
    const std::optional<double> k = Number(text.substr(3));
    return k ? std::optional<double>(std::pow(10.0, *k)) : std::nullopt;
  }
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return value;
}

// A value: "v", or a range "[min, max]". Empty if it is neither.
std::vector<double> Values(const std::string& text) {
  std::vector<std::string> parts;
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
    std::stringstream inner(text.substr(1, text.size() - 2));
    for (std::string part; std::getline(inner, part, ',');) parts.push_back(Trimmed(part));
    if (parts.size() != 2) return {};
  } else {
    parts.push_back(text);
  }
  std::vector<double> values;
  for (const std::string& part : parts) {
    const std::optional<double> v = Number(part);
    if (!v) return {};
    values.push_back(*v);
  }
  return values;
}

// One row of a table, for one section's column.
struct Documented {
  std::string value;  // "0.30", "[0.25, 0.60]"
  std::string valid;  // "[0, 1]", "within [0, 10]", "an integer in [1, 100000]"
  int line = 0;
};

std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::stringstream in(row);
  std::string cell;
  std::getline(in, cell, '|');  // before the first '|'
  while (std::getline(in, cell, '|')) cells.push_back(Trimmed(cell));
  if (!cells.empty() && cells.back().empty()) cells.pop_back();  // after the last '|'
  return cells;
}

std::string Unquoted(const std::string& cell) {  // `name` -> name; "" if not in backticks
  if (cell.size() < 3 || cell.front() != '`' || cell.back() != '`') return "";
  return cell.substr(1, cell.size() - 2);
}

// The tables of the README's section "Random mechanisms": a table whose header row starts with
// "field" has a column per section (its name in backticks) and a column "valid"; each row a field
// (in backticks). Returns "section.field" -> what it says; a malformed row adds to `errors`.
std::map<std::string, Documented> ReadmeTables(const std::string& readme, std::vector<std::string>* errors) {
  std::map<std::string, Documented> out;
  const std::size_t begin = readme.find("\n## Random mechanisms");
  const std::size_t end = readme.find("\n## ", begin + 1);
  if (begin == std::string::npos) {
    errors->push_back("worlds/README.md has no section '## Random mechanisms'");
    return out;
  }
  int line_number = 1 + static_cast<int>(std::count(readme.begin(), readme.begin() + static_cast<long>(begin), '\n'));
  std::stringstream section(readme.substr(begin + 1, end == std::string::npos ? std::string::npos : end - begin - 1));
  std::vector<std::string> header;  // of the table being read; empty outside one
  for (std::string line; std::getline(section, line); ++line_number) {
    if (line.rfind("|", 0) != 0) {
      header.clear();
      continue;
    }
    const std::vector<std::string> cells = Cells(line);
    if (header.empty()) {
      if (!cells.empty() && cells[0] == "field") header = cells;
      continue;
    }
    if (line.rfind("|---", 0) == 0) continue;
    const std::string where = "worlds/README.md:" + std::to_string(line_number);
    const std::string key = cells.empty() ? "" : Unquoted(cells[0]);
    if (key.empty() || cells.size() != header.size()) {
      errors->push_back(where + ": expected `field` and " + std::to_string(header.size() - 1) + " more cells");
      continue;
    }
    std::string valid;
    for (std::size_t c = 1; c < header.size(); ++c)
      if (header[c] == "valid") valid = cells[c];
    for (std::size_t c = 1; c < header.size(); ++c) {
      const std::string name = Unquoted(header[c]);
      if (name.empty() || cells[c].empty()) continue;  // a column of text; a field the section lacks
      if (!out.emplace(name + "." + key, Documented{cells[c], valid, line_number}).second)
        errors->push_back(where + ": " + name + "." + key + " is documented twice");
    }
  }
  return out;
}

// The file's values: "section.field" -> the number or the range.
std::map<std::string, std::vector<double>> FileValues(const std::string& yaml) {
  std::map<std::string, std::vector<double>> out;
  const YAML::Node root = YAML::Load(yaml);
  for (const auto& section : root)
    for (const auto& field : section.second) {
      std::vector<double>& values = out[section.first.Scalar() + "." + field.first.Scalar()];
      if (field.second.IsSequence()) {
        for (const auto& v : field.second) values.push_back(v.as<double>());
      } else {
        values.push_back(field.second.as<double>());
      }
    }
  return out;
}

std::string Text(const std::vector<double>& values) {
  std::ostringstream out;
  if (values.size() == 1) {
    out << values[0];
  } else {
    out << "[";
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
    out << "]";
  }
  return out.str();
}

// Every way the README's tables and a ranges file differ, one message each.
std::vector<std::string> Differences(const std::string& readme, const std::string& yaml) {
  std::vector<std::string> differences;
  const std::map<std::string, Documented> documented = ReadmeTables(readme, &differences);
  const std::map<std::string, std::vector<double>> file = FileValues(yaml);
  for (const auto& [name, doc] : documented) {
    const std::string where = "worlds/README.md:" + std::to_string(doc.line) + ": " + name;
    const auto in_file = file.find(name);
    const std::vector<double> values = Values(doc.value);
    if (in_file == file.end())
      differences.push_back(where + " is not in the file");
    else if (values.empty())
      differences.push_back(where + ": '" + doc.value + "' is neither a number nor [min, max]");
    else if (values != in_file->second)
      differences.push_back(where + " is " + doc.value + ", the file has " + Text(in_file->second));
  }
  for (const auto& [name, values] : file)
    if (documented.count(name) == 0)
      differences.push_back(name + " (" + Text(values) + " in the file) is in no table of worlds/README.md");
  return differences;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

TEST(RangesReadmeTest, TheReadmeTablesHoldEveryValueOfTheShippedFile) {
  const std::vector<std::string> differences = Differences(Readme(), ShippedFile());
  EXPECT_TRUE(differences.empty()) << Joined(differences);
  std::vector<std::string> errors;
  EXPECT_EQ(ReadmeTables(Readme(), &errors).size(), RandomMechanismRangesFields().size());
}

TEST(RangesReadmeTest, TheReadmeSaysEveryFieldsValidIntervalAsTheReaderChecksIt) {
  std::vector<std::string> errors;
  const std::map<std::string, Documented> documented = ReadmeTables(Readme(), &errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  for (const RangesField& field : RandomMechanismRangesFields()) {
    const std::string name = field.section + "." + field.key;
    const auto doc = documented.find(name);
    if (doc == documented.end()) {
      ADD_FAILURE() << name << " is in no table of worlds/README.md";
      continue;
    }
    const char* prefix = field.kind == RangesField::Kind::kRange     ? "within "
                         : field.kind == RangesField::Kind::kInteger ? "an integer in "
                                                                     : "";
    const std::string& valid = doc->second.valid;
    const bool prefixed = valid.rfind(prefix, 0) == 0;
    const std::vector<double> bounds = prefixed ? Values(valid.substr(std::string(prefix).size())) : std::vector<double>{};
    EXPECT_TRUE(prefixed && bounds == (std::vector<double>{field.min, field.max}))
        << "worlds/README.md:" << doc->second.line << ": " << name << " valid '" << valid << "', the reader checks '"
        << prefix << Text({field.min, field.max}) << "'";
  }
}

// The check can fail: a value edited in either alone, a row gone, a field the file does not have.
TEST(RangesReadmeTest, AnEditOfTheReadmeOrOfTheFileAloneFails) {
  const std::string readme = Readme(), file = ShippedFile();
  auto differences = [](const std::string& a, const std::string& b) { return Joined(Differences(a, b)); };
  EXPECT_NE(differences(ReplaceFirst(readme, "| `weight_sash` | 0.15 |", "| `weight_sash` | 0.16 |"), file)
                .find("kinds.weight_sash is 0.16, the file has 0.15"),
            std::string::npos);
  EXPECT_NE(differences(readme, ReplaceFirst(file, "weight_sash: 0.15", "weight_sash: 0.16"))
                .find("kinds.weight_sash is 0.15, the file has 0.16"),
            std::string::npos);
  EXPECT_NE(differences(readme, ReplaceFirst(file, "target_m: [0.15, 0.30]\n  upper_beyond_target_m: 0.05\nsash:",
                                             "target_m: [0.15, 0.31]\n  upper_beyond_target_m: 0.05\nsash:"))
                .find("drawer.target_m is [0.15, 0.30], the file has [0.15, 0.31]"),
            std::string::npos);
  EXPECT_NE(differences(ReplaceFirst(readme, "| `max_attempts` | 200 |", "| `max_tries` | 200 |"), file)
                .find("checks.max_attempts (200 in the file) is in no table"),
            std::string::npos);
  EXPECT_NE(differences(ReplaceFirst(readme, "| `thickness_m` | 0.02 | 0.02 |", "| `thickness_m` | 0.02 | 2 cm |"), file)
                .find("flap_door.thickness_m: '2 cm' is neither a number nor [min, max]"),
            std::string::npos);
  EXPECT_NE(differences(readme, ReplaceFirst(file, "  max_attempts: 200", "  max_tries: 200"))
                .find("checks.max_attempts is not in the file"),
            std::string::npos);
}

}  // namespace
}  // namespace ajar::scenario
