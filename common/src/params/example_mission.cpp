// The annotated example mission (--example of every program), written from the declarations.
#include <algorithm>
#include <sstream>

#include "auv/common/params.hpp"

namespace auv::params {
namespace {

// The value a key has in the example: its example value, else its default.
std::string example_value(const ParamDecl& d) {
  return d.example.empty() || d.example == "-" ? d.default_yaml : d.example;
}

// Whether a key applies to the example's own choices (e.g. not x0_m when the target is a cable).
bool applies(const ParamTable& table, const ParamDecl& d) {
  for (const Condition& c : d.applies_when) {
    const ParamDecl* other = table.find(c.key);
    if (!other || std::find(c.values.begin(), c.values.end(), example_value(*other)) == c.values.end()) return false;
  }
  return true;
}

std::string conditions_text(const ParamDecl& d) {
  std::string out;
  for (const Condition& c : d.applies_when) {
    std::string values;
    for (const auto& v : c.values) values += (values.empty() ? "" : " | ") + v;
    out += (out.empty() ? "" : ", ") + c.key + ": " + values;
  }
  return out;
}

std::string leaf_name(const std::string& key) {
  const auto dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// "[m] meaning (a | b) (optional, default 1)": what the comment after a key says.
std::string annotation(const ParamDecl& d, bool applicable) {
  std::string out = d.unit.empty() ? "" : "[" + d.unit + "] ";
  out += d.meaning;
  if (d.type == ParamType::kEnum) {
    std::string values;
    for (const auto& v : d.choices) values += (values.empty() ? "" : " | ") + v;
    out += " (" + values + ")";
  }
  if (!d.required) {
    if (!d.default_yaml.empty() && d.default_yaml != example_value(d))
      out += " (optional, default " + d.default_yaml + ")";
    else if (!d.absent_means.empty()) out += " (optional; absent: " + d.absent_means + ")";
    else out += " (optional)";
  }
  if (!applicable) out += " (when " + conditions_text(d) + ")";
  return out;
}

// The example fits 100 columns (every program's --example): a comment too long to follow its key
// goes on the lines above it, wrapped, at the key's indent.
constexpr std::size_t kColumns = 100;

void write_comment_lines(std::ostringstream& out, int indent, const std::string& text) {
  const std::string lead = std::string(indent, ' ') + "# ";
  std::string line = lead;
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (line.size() > lead.size() && line.size() + 1 + w.size() > kColumns) {
      out << line << "\n";
      line = lead;
    }
    line += (line.size() > lead.size() ? " " : "") + w;
  }
  if (line.size() > lead.size()) out << line << "\n";
}

void write_line(std::ostringstream& out, int indent, bool commented, const std::string& code,
                const std::string& comment) {
  std::string line = std::string(indent, ' ') + (commented ? "# " : "") + code;
  if (commented && comment.empty() && line.size() > kColumns) {  // a note of its own: wrapped
    write_comment_lines(out, indent, code);
    return;
  }
  if (!comment.empty()) {
    std::string with = line;
    if (with.size() < 40) with.resize(40, ' ');
    with += "  # " + comment;
    if (with.size() > kColumns) {
      write_comment_lines(out, indent, comment);
    } else {
      line = with;
    }
  }
  out << line << "\n";
}

void write_entries(std::ostringstream& out, const ParamTable& table, const std::string& parent, int indent,
                   bool commented_parent) {
  for (const ParamDecl* d : table.children(parent)) {
    const bool applicable = applies(table, *d);
    const bool commented = commented_parent || !applicable || d->example == "-";
    const std::string name = leaf_name(d->key);
    if (!d->section_title.empty()) out << "\n# " << d->section_title << "\n";
    if (d->type == ParamType::kMap) {
      write_line(out, indent, commented, name + ":", annotation(*d, applicable));
      write_entries(out, table, d->key, indent + 2, commented);
    } else if (d->type == ParamType::kList) {
      write_line(out, indent, commented, name + ":", annotation(*d, applicable));
      std::string each;
      for (const ParamDecl* item : table.children(d->key))
        each += (each.empty() ? "" : "; ") + leaf_name(item->key) +
                (item->unit.empty() ? "" : " [" + item->unit + "]") + ": " + item->meaning;
      write_line(out, indent + 2, true, "each entry: " + each, "");
      for (const std::string& item : d->example_items) write_line(out, indent + 2, commented, "- " + item, "");
    } else {
      write_line(out, indent, commented, name + ": " + example_value(*d), annotation(*d, applicable));
    }
  }
}

}  // namespace

std::string example_mission() {
  std::ostringstream out;
  out << "# yaml-language-server: $schema=../mission.schema.json\n"
         "# An example mission: every key of a mission file, with its meaning. Written from the parameter\n"
         "# declarations (common/src/params/), as are docs/parameters.md and config/mission.schema.json.\n"
         "# Keys that do not apply to this mission's choices (a cable target, the pure pursuit law) are\n"
         "# commented out with the condition under which they apply. Paths are relative to this file\n"
         "# (saved in config/missions/, it flies as it is).\n";
  write_entries(out, mission_params(), "", 0, false);
  return out.str();
}

}  // namespace auv::params
