// cases/valvefsi-case.schema.json from the key declarations: a table per declared Table, nested
// by its heading's path ("[mesh.geometry]" inside "mesh", "[boundary.NAME]" as any member of
// "boundary"), each key's type, range, choices, default and KEYS.md meaning.
#include "apps/case/keys_schema.hpp"

#include "apps/case/case_keys.hpp"

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <sstream>

namespace valvefsi::cases {
namespace {
using namespace detail;

// A JSON object whose members keep their order; a member's value is JSON text already, or an
// object of its own (printed over several lines).
struct Object {
  struct Member {
    std::string name, text;
    const Object* object = nullptr;
  };
  std::vector<Member> members;
  Object& add(std::string name, std::string text) {
    members.push_back({std::move(name), std::move(text)});
    return *this;
  }
};

// A JSON string: TOML's basic-string escapes (\", \\, \u00XX for control characters) are JSON's.
std::string json_string(std::string_view s) { return quote(s); }

// An object on one line: {"type": "number", "minimum": 0}.
std::string inline_object(const Object& o) {
  std::string r = "{";
  for (std::size_t i = 0; i < o.members.size(); ++i)
    r += (i ? ", " : "") + json_string(o.members[i].name) + ": " + o.members[i].text;
  return r + "}";
}

void print(std::ostream& out, const Object& o, int indent) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  out << "{\n";
  for (std::size_t i = 0; i < o.members.size(); ++i) {
    out << pad << json_string(o.members[i].name) << ": ";
    if (o.members[i].object)
      print(out, *o.members[i].object, indent + 2);
    else
      out << o.members[i].text;
    out << (i + 1 < o.members.size() ? ",\n" : "\n");
  }
  out << std::string(static_cast<std::size_t>(indent), ' ') << "}";
}

// The TOML text of a default as JSON, or "" where JSON cannot say it (inf, nan) or there is none.
std::string default_json(const std::string& toml) {
  if (toml.empty() || toml.find("inf") != std::string::npos || toml.find("nan") != std::string::npos) return "";
  return toml;  // TOML floats, strings (basic, escaped as JSON), booleans and arrays of them are JSON
}

void add_range(Object& o, const Range& r) {
  if (r.lo) o.add(r.lo_open ? "exclusiveMinimum" : "minimum", shortest_number(*r.lo));
  if (r.hi) o.add(r.hi_open ? "exclusiveMaximum" : "maximum", shortest_number(*r.hi));
}

// The JSON type of a key, with its range or choices.
template <class S>
void add_type(Object& o, const Key<S>& k) {
  constexpr std::string_view kPoint = R"({"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2})";
  constexpr std::string_view kPoint3 = R"({"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3})";
  switch (k.field.kind) {
    case Kind::Number: o.add("type", "\"number\""), add_range(o, k.range); return;
    case Kind::Integer: o.add("type", "\"integer\""), add_range(o, k.range); return;
    case Kind::Boolean: o.add("type", "\"boolean\""); return;
    case Kind::String:
    case Kind::Path: o.add("type", "\"string\""); return;
    case Kind::Choice: {
      std::string names = "[";
      for (std::string_view n : k.field.names()) names += (names.size() > 1 ? ", " : "") + json_string(n);
      o.add("type", "\"string\"").add("enum", names + "]");
      return;
    }
    case Kind::Point: o.add("type", "\"array\"").add("items", "{\"type\": \"number\"}").add("minItems", "2").add("maxItems", "2"); return;
    case Kind::Points: o.add("type", "\"array\"").add("items", std::string(kPoint)); return;
    case Kind::Points3: o.add("type", "\"array\"").add("items", std::string(kPoint3)); return;
    case Kind::Numbers: o.add("type", "\"array\"").add("items", "{\"type\": \"number\"}"); return;
    case Kind::Strings: o.add("type", "\"array\"").add("items", "{\"type\": \"string\"}"); return;
  }
}

// The description an editor shows on hover: the meaning, the unit, the rules beyond the type.
template <class S>
std::string description(const Key<S>& k) {
  std::string d(k.doc.meaning);
  if (!k.unit.empty()) d.append(" Unit: ").append(k.unit).append(".");
  if (!k.doc.allowed.empty()) d.append(" Allowed: ").append(k.doc.allowed).append(".");
  if (!k.doc.fallback.empty()) d.append(" Default: ").append(k.doc.fallback).append(".");
  return d;
}

template <class S>
std::string key_schema(const Key<S>& k) {
  Object o;
  add_type(o, k);
  o.add("description", json_string(description(k)));
  if (k.missing.empty() && k.doc.fallback.empty())
    if (const std::string d = default_json(k.field.toml(S{})); !d.empty()) o.add("default", d);
  return inline_object(o);
}

// One table of the case: its keys' schemas, the keys required wherever the table is.
struct TableSchema {
  std::string path;  // "mesh.geometry", "boundary.NAME"
  bool required = false, at_least_one = false;
  std::string prose;
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<std::string> required_keys;
};

template <class S>
TableSchema table_schema(const Table<S>& t) {
  const auto a = t.heading.find('['), b = t.heading.find(']');
  TableSchema s;
  s.path = std::string(t.heading.substr(a + 1, b - a - 1));
  s.required = t.heading.find("(req)") != std::string_view::npos;
  s.at_least_one = t.heading.find("(at least one)") != std::string_view::npos;
  s.prose = trim(t.prose);
  for (const Group<S>& g : t.groups)
    for (const Key<S>& k : g.keys) {
      s.keys.emplace_back(std::string(k.name), key_schema(k));
      // Required where it applies; a key that applies only to some cases is the reader's to ask.
      if (!k.missing.empty() && !k.applies) s.required_keys.emplace_back(k.name);
    }
  return s;
}

class SchemaTree {
 public:
  explicit SchemaTree(std::vector<TableSchema> tables) : tables_(std::move(tables)) {}

  // The object schema of the table at `path` ("" for the case file itself), its sub-tables
  // nested as properties; the Objects live in `store` so members may point at them.
  const Object& table(const std::string& path) {
    Object& o = store_.emplace_back();
    const TableSchema* own = find(path);
    o.add("type", "\"object\"");
    if (own && !own->prose.empty()) o.add("description", json_string(own->prose));
    Object& properties = store_.emplace_back();
    std::string required;
    if (own)
      for (const auto& [name, text] : own->keys) properties.add(name, text);
    if (own)
      for (const std::string& k : own->required_keys) required += (required.empty() ? "" : ", ") + json_string(k);
    for (const TableSchema& child : tables_) {
      const std::string name = child_name(path, child.path);
      if (name.empty()) continue;
      properties.members.push_back({name, "", &table(child.path)});
      if (child.required) required += (required.empty() ? "" : ", ") + json_string(name);
    }
    for (const TableSchema& child : tables_)
      if (is_wildcard_child(path, child.path)) add_wildcard(properties, child, required);
    o.members.push_back({"properties", "", &properties});
    if (!required.empty()) o.add("required", "[" + required + "]");
    o.add("additionalProperties", "false");
    return o;
  }

 private:
  const TableSchema* find(const std::string& path) const {
    for (const TableSchema& t : tables_)
      if (t.path == path) return &t;
    return nullptr;
  }
  // "geometry" for ("mesh", "mesh.geometry"); "" when `path` is not `parent`'s direct child.
  static std::string child_name(const std::string& parent, const std::string& path) {
    const std::string prefix = parent.empty() ? "" : parent + ".";
    if (path.compare(0, prefix.size(), prefix) != 0 || path.size() == prefix.size()) return "";
    const std::string rest = path.substr(prefix.size());
    return rest.find('.') == std::string::npos ? rest : "";
  }
  // ("", "boundary.NAME"): a table of `parent` whose every member is a table of that path.
  static bool is_wildcard_child(const std::string& parent, const std::string& path) {
    const std::string prefix = parent.empty() ? "" : parent + ".";
    if (path.compare(0, prefix.size(), prefix) != 0) return false;
    const std::string rest = path.substr(prefix.size());
    const auto dot = rest.find('.');
    return dot != std::string::npos && rest.substr(dot + 1) == "NAME";
  }
  // "[boundary.NAME]": "boundary" is a table whose every member is a boundary table.
  void add_wildcard(Object& properties, const TableSchema& child, std::string& required) {
    const std::string parent = child.path.substr(0, child.path.rfind('.'));
    const std::string name = parent.substr(parent.rfind('.') + 1);
    Object& holder = store_.emplace_back();
    holder.add("type", "\"object\"");
    holder.add("description", json_string("One table per NAME; see [" + child.path + "]."));
    if (child.at_least_one) holder.add("minProperties", "1");
    holder.members.push_back({"additionalProperties", "", &table(child.path)});
    properties.members.push_back({name, "", &holder});
    if (child.required || child.at_least_one) required += (required.empty() ? "" : ", ") + json_string(name);
  }

  std::vector<TableSchema> tables_;
  std::deque<Object> store_;
};

}  // namespace

std::string keys_schema_json() {
  SchemaTree tree({table_schema(kCaseTable), table_schema(kMeshTable), table_schema(kChannelCylinderTable),
                   table_schema(kValveChannelTable), table_schema(kBlockChannelTable),
                   table_schema(kBileafletChannelTable), table_schema(kGeometryTable),
                   table_schema(kChannelCylinder3dTable), table_schema(kBodyTable),
                   table_schema(kBeamTable), table_schema(kContactTable), table_schema(kMeshMotionTable),
                   table_schema(kCouplingTable), table_schema(kFluidTable), table_schema(kIndicesTable),
                   table_schema(kBoundaryTable), table_schema(kClosedPhaseTable), table_schema(kTimeTable),
                   table_schema(kNewtonTable), table_schema(kLinearSolverTable), table_schema(kForcesTable), table_schema(kOutputTable)});
  Object root;
  root.add("$schema", "\"http://json-schema.org/draft-07/schema#\"")
      .add("title", "\"ValveFSI case file\"");
  const Object& body = tree.table("");
  // The case file is the root table: its members are the root's own.
  for (const Object::Member& m : body.members) root.members.push_back(m);
  std::ostringstream out;
  print(out, root, 0);
  out << "\n";
  return out.str();
}

}  // namespace valvefsi::cases
