#include "mesh/msh_preflight.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <unordered_set>

namespace valvefsi::mesh {
namespace {

struct Refused {  // a count that does not fit, or a section that is not read
  std::string why;
};
struct Lost {};  // the layout cannot be followed further: Gmsh's reader fails here too

constexpr const char* kUnsupported[] = {"PartitionedEntities", "Periodic",        "GhostElements",
                                        "Parametrizations",    "NodeData",        "ElementData",
                                        "ElementNodeData",     "InterpolationScheme", "ParametricNodes"};

// Nodes of each MSH element type 1..137, as Gmsh 4.8 gives them (getElementProperties; -1: a
// type it does not know). Gmsh's own lookup builds the type's polynomial basis, which is slow
// and, for prisms, frees with delete what it allocated with new[] (found by tests/fuzz).
constexpr int kNodesOfType[] = {
    2,   3,   4,   4,   8,   6,   5,   3,   6,   9,   10,  27,  18,  14,  1,   8,   20,  15,  13,  9,
    10,  12,  15,  15,  21,  4,   5,   6,   20,  35,  56,  22,  28,  0,   0,   16,  25,  36,  12,  16,
    20,  28,  36,  45,  55,  66,  49,  64,  81,  100, 121, 18,  21,  24,  27,  30,  24,  28,  32,  36,
    40,  7,   8,   9,   10,  11,  -1,  -1,  0,   -1,  84,  120, 165, 220, 286, -1,  -1,  -1,  34,  40,
    46,  52,  58,  1,   1,   1,   1,   1,   1,   -1,  -1,  64,  125, 216, 343, 512, 729, 1000, 32, 44,
    56,  68,  80,  92,  104, -1,  -1,  -1,  -1,  -1,  -1,  -1,  -1,  -1,  -1,  -1,  -1,  30,  55,  91,
    140, 204, 285, 385, 21,  29,  37,  45,  53,  61,  69,  1,   0,   0,   0,   0,   16};
static_assert(std::size(kNodesOfType) == 137);

// 0 for a type Gmsh does not know: its readers take no nodes for it too.
std::uint64_t nodes_of(long long type) {
  return type >= 1 && type <= 137 ? std::uint64_t(std::max(0, kNodesOfType[type - 1])) : 0;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Follows the file as Gmsh's readers (GModelIO_MSH2.cpp, GModelIO_MSH4.cpp) do: lines as fgets
// gives them, numbers as fscanf or fread takes them.
class Walk {
 public:
  explicit Walk(std::string_view b) : b_(b) {}

  std::string problem() {
    try {
      std::string_view l;  // the line a section starts on
      while (true) {
        while (l.empty() || l[0] != '$') {
          if (p_ >= b_.size()) return "";
          l = line(fgets_size());
        }
        // Gmsh compares the line's bytes with strncmp, and names the section's end from the
        // line as a C string (to a NUL byte, if there is one).
        const std::string_view raw = l.substr(1);
        const std::string name(raw.substr(0, raw.find('\0')));
        for (const char* s : kUnsupported)
          if (starts_with(raw, s))
            throw Refused{"section $" + std::string(s) + " is not supported: ValveFSI reads a plain mesh"};
        if (starts_with(raw, "MeshFormat")) format();
        else if (msh4_ && starts_with(raw, "PhysicalNames")) physical_names4();
        else if (msh4_ && starts_with(raw, "Nodes")) nodes4();
        else if (msh4_ && starts_with(raw, "Elements")) elements4();
        else if (msh4_ && binary_ && starts_with(raw, "Entities")) entities4();
        else if (!msh4_ && (starts_with(raw, "NO") || starts_with(raw, "Nodes"))) nodes2();
        else if (!msh4_ && (starts_with(raw, "Elements") || starts_with(raw, "ELM"))) elements2();
        // Where the next section is looked for: Gmsh 4.8's MSH 4 reader goes past the line
        // "$End<name>"; its MSH 2 reader only to the next line that starts with '$', which
        // may be any (tried: a broken "$EndMeshFormat" does not stop it).
        if (msh4_) {
          const std::string end = "End" + name;
          while (p_ < b_.size() && !starts_with(line(fgets_size()).substr(1), end)) {
          }
          l = {};
        } else {
          do {
            if (p_ >= b_.size()) return "";
            l = line(fgets_size());
          } while (l[0] != '$');
        }
      }
    } catch (const Refused& r) {
      return r.why;
    } catch (const Lost&) {
      return "";
    }
  }

 private:
  std::size_t fgets_size() const { return msh4_ ? 1024 : 256; }
  std::size_t left() const { return b_.size() - p_; }
  static std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
    return s;
  }

  // What fgets(str, size) reads: up to and with a line break, at most size - 1 characters.
  std::string_view line(std::size_t size) {
    if (p_ >= b_.size()) throw Lost{};
    const std::size_t nl = b_.find('\n', p_);
    const std::size_t n = std::min((nl == std::string_view::npos ? b_.size() : nl + 1) - p_, size - 1);
    const std::string_view l = b_.substr(p_, n);
    p_ += n;
    return l;
  }

  // The next number as fscanf's %lu reads it: a sign and digits, up to the first other
  // character (%lu negates a '-'; beyond 64 bits: the largest). %d: the same, cut to an int as
  // glibc does.
  static bool scan_integer(std::string_view s, std::size_t& p, long long& v) {
    while (p < s.size() && is_space(s[p])) ++p;
    std::size_t q = p + (p < s.size() && (s[p] == '+' || s[p] == '-'));
    const std::size_t digits = q;
    while (q < s.size() && s[q] >= '0' && s[q] <= '9') ++q;
    if (q == digits) return false;
    v = std::strtoll(std::string(s.substr(p, q - p)).c_str(), nullptr, 10);
    p = q;
    return true;
  }
  long long integer() {
    long long v = 0;
    if (!scan_integer(b_, p_, v)) throw Lost{};
    return v;
  }
  long long int32() { return int(integer()); }
  // A count alone on a line, as sscanf(line, "%d") reads it.
  long long count_line(const char* section) {
    std::size_t q = 0;
    long long v = 0;
    if (!scan_integer(line(fgets_size()), q, v))
      throw Refused{std::string(section) + " does not start with its count"};
    return int(v);
  }
  // The next number as fscanf's %lf reads it: as much as strtod takes, so "0.5.1" is two.
  void real() {
    while (p_ < b_.size() && is_space(b_[p_])) ++p_;
    std::size_t q = p_;
    while (q < b_.size() && !is_space(b_[q])) ++q;
    const std::string t(b_.substr(p_, q - p_));
    char* end = nullptr;
    std::strtod(t.c_str(), &end);
    if (end == t.c_str()) throw Lost{};
    p_ += std::size_t(end - t.c_str());
  }
  void skip_integers(std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) integer();  // %lu and %d alike
  }
  void skip_reals(std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) real();
  }

  template <class T>
  T raw() {
    if (left() < sizeof(T)) throw Lost{};
    T v;
    std::memcpy(&v, b_.data() + p_, sizeof v);
    if (swap_) {
      auto* c = reinterpret_cast<unsigned char*>(&v);
      std::reverse(c, c + sizeof v);
    }
    p_ += sizeof v;
    return v;
  }
  void skip_bytes(std::uint64_t n) {
    if (n > left()) throw Lost{};
    p_ += std::size_t(n);
  }

  // Refuses a count of things, each at least `bytes` long, that the rest of the file cannot hold.
  void fits(std::uint64_t n, std::uint64_t bytes, const char* section, const char* what) {
    if (n > left() / bytes)
      throw Refused{section + std::string(" declares ") + std::to_string(n) + " " + what + " in " +
                    std::to_string(left()) + " bytes"};
  }
  void fits_signed(long long n, const char* section, const char* what) {
    if (n < 0) throw Refused{section + std::string(" declares ") + std::to_string(n) + " " + what};
    fits(std::uint64_t(n), 1, section, what);
  }

  void format() {
    const std::string l(line(fgets_size()));
    char* end = nullptr;
    version_ = std::strtod(l.c_str(), &end);
    // Gmsh has a third reader for MSH 3 and reads MSH 1 as 2: neither is walked here.
    if (!((version_ >= 2 && version_ < 3) || (version_ >= 4 && version_ < 5)))
      throw Refused{"MSH format version '" + std::string(trimmed(l)) + "' is not supported (2.x and 4.x are)"};
    // Gmsh picks its reader by the first $MeshFormat; a later one changes only the version that
    // reader goes by (a MSH 4 reader told 2.2 reads the 4.0 layout).
    if (!format_seen_) msh4_ = version_ >= 4, format_seen_ = true;
    if (std::strtol(end, nullptr, 10) != 0) {  // and it stays binary: Gmsh never resets it
      binary_ = true;
      swap_ = raw<std::int32_t>() != 1;
    }
  }

  // Gmsh 4.8 indexes an array of the four dimensions with each name's dimension unchecked:
  // 9 or -1 crashed the program (SIGSEGV, found by tests/fuzz).
  void physical_names4() {
    const long long n = count_line("$PhysicalNames");
    for (long long k = 0; k < n; ++k) {
      const long long dim = int32(), tag = int32();
      if (dim < 0 || dim > 3)
        throw Refused{"$PhysicalNames gives physical group " + std::to_string(tag) + " the dimension " +
                      std::to_string(dim)};
      line(256);
    }
  }

  // The first line of an MSH 4 $Nodes or $Elements section: its blocks and its total (then the
  // smallest and largest tag, unused here).
  std::pair<std::uint64_t, std::uint64_t> blocks_and_total4() {
    std::uint64_t blocks = 0, total = 0;
    if (binary_) {
      blocks = raw<std::uint64_t>(), total = raw<std::uint64_t>(), raw<std::uint64_t>(), raw<std::uint64_t>();
    } else {
      blocks = std::uint64_t(integer()), total = std::uint64_t(integer());
      if (version_ >= 4.1) integer(), integer();
    }
    return {blocks, total};
  }

  void nodes4() {
    const auto [blocks, total] = blocks_and_total4();
    fits(total, 1, "$Nodes", "nodes");
    std::uint64_t in_blocks = 0;
    for (std::uint64_t k = 0; k < blocks; ++k) {
      long long dim = 0, parametric = 0, n = 0;
      if (binary_) {
        dim = raw<std::int32_t>(), raw<std::int32_t>(), parametric = raw<std::int32_t>();
        n = std::int64_t(raw<std::uint64_t>());
      } else if (version_ >= 4.1) {
        dim = int32(), int32(), parametric = int32(), n = integer();
      } else {
        int32(), dim = int32(), parametric = int32(), n = integer();
      }
      if (dim < 0 || dim > 3) throw Lost{};  // Gmsh: "Invalid dimension"
      // Gmsh fills an array of the declared total from the blocks, unchecked: blocks holding
      // more nodes wrote past its end (heap corruption, SIGSEGV later; found by tests/fuzz).
      if (std::uint64_t(n) > total - in_blocks)
        throw Refused{"$Nodes: its blocks hold more nodes than the " + std::to_string(total) + " it declares"};
      in_blocks += std::uint64_t(n);
      const std::uint64_t per_node = 3 + (parametric ? std::uint64_t(dim) : 0);
      if (binary_) {  // the tags, then the coordinates, each read into an array of their size
        fits(std::uint64_t(n), 8, "$Nodes", "nodes in a block");
        skip_bytes(std::uint64_t(n) * 8);
        fits(std::uint64_t(n), 8 * per_node, "$Nodes", "nodes in a block");
        skip_bytes(std::uint64_t(n) * 8 * per_node);
      } else if (version_ >= 4.1) {  // the tags, then the coordinates
        fits(std::uint64_t(n), 1, "$Nodes", "nodes in a block");
        skip_integers(std::uint64_t(n));
        skip_reals(std::uint64_t(n) * per_node);
      } else {  // each node's tag and coordinates
        fits(std::uint64_t(n), 1, "$Nodes", "nodes in a block");
        for (long long k = 0; k < n; ++k) integer(), skip_reals(per_node);
      }
    }
  }

  void elements4() {
    const auto [blocks, total] = blocks_and_total4();
    fits(total, 1, "$Elements", "elements");
    std::uint64_t in_blocks = 0;
    for (std::uint64_t k = 0; k < blocks; ++k) {
      long long type = 0, n = 0;
      if (binary_) {
        raw<std::int32_t>(), raw<std::int32_t>(), type = raw<std::int32_t>();
        n = std::int64_t(raw<std::uint64_t>());
      } else {
        int32(), int32(), type = int32(), n = integer();
      }
      if (std::uint64_t(n) > total - in_blocks)  // as for the nodes
        throw Refused{"$Elements: its blocks hold more elements than the " + std::to_string(total) + " it declares"};
      in_blocks += std::uint64_t(n);
      const std::uint64_t nodes = nodes_of(type);
      if (binary_) {  // read into one array of the block's size: a tag and the nodes of each
        fits(std::uint64_t(n), 8 * (1 + nodes), "$Elements", "elements in a block");
        for (long long e = 0; e < n; ++e) {
          raw<std::uint64_t>();
          for (std::uint64_t k = 0; k < nodes; ++k) node_tag(raw<std::uint64_t>());
        }
      } else {  // a tag, then the rest of its line (fgets of 10000) holds the nodes
        fits(std::uint64_t(n), 1, "$Elements", "elements in a block");
        for (long long e = 0; e < n; ++e) {
          integer();
          // Gmsh takes the nodes from the line with sscanf(str, "%lu %[0-9- ]"): a node, then
          // the rest of the line as far as it holds only digits, '-' and spaces.
          std::string_view rest = line(10000);
          for (std::uint64_t k = 0; k < nodes; ++k) {
            std::size_t q = 0;
            long long v = 0;
            if (!scan_integer(rest, q, v)) throw Lost{};  // Gmsh fails on this element
            node_tag(std::uint64_t(v));  // as %lu: "-1" is 2^64 - 1
            if (k + 1 == nodes) break;
            while (q < rest.size() && is_space(rest[q])) ++q;
            std::size_t r = q;
            while (r < rest.size() && ((rest[r] >= '0' && rest[r] <= '9') || rest[r] == '-' || rest[r] == ' ')) ++r;
            if (r == q) throw Lost{};
            rest = rest.substr(q, r - q);
          }
        }
      }
    }
  }

  // Gmsh looks an element's nodes up by an int: a tag beyond one read out of bounds
  // (GModel::getMeshVertexByTag with a negative index: SIGSEGV, found by tests/fuzz).
  static void node_tag(std::uint64_t tag) {
    if (tag > std::uint64_t(std::numeric_limits<int>::max()))
      throw Refused{"$Elements names node " + std::to_string(tag) + ", beyond the tags Gmsh can look up (" +
                    std::to_string(std::numeric_limits<int>::max()) + ")"};
  }

  void entities4() {  // binary only: each entity's physical tags and bounding entities are arrays
    std::uint64_t count[4];
    for (auto& c : count) c = raw<std::uint64_t>();
    for (int dim = 0; dim < 4; ++dim)
      for (std::uint64_t k = 0; k < count[dim]; ++k) {
        raw<std::int32_t>();
        skip_bytes(8 * (dim > 0 ? 6 : 3));
        for (int list = 0; list < (dim > 0 ? 2 : 1); ++list) {
          const auto n = raw<std::uint64_t>();
          fits(n, 4, "$Entities", list == 0 ? "physical tags of an entity" : "bounding entities of an entity");
          skip_bytes(4 * n);
        }
      }
  }

  // The MSH 2 reader's nodes, for the elements' references: with tags 1..n it keeps them in an
  // array it indexes with a bound one too large, so node n + 1 was read past its end (SIGSEGV
  // later, found by tests/fuzz). Each $Nodes replaces the ones before, as in Gmsh.
  void nodes2() {
    const long long n = count_line("$Nodes");
    node_tags_.clear();
    for (long long k = 0; k < n; ++k) {
      if (binary_) {
        node_tags_.insert(raw<std::int32_t>());
        skip_bytes(24);
      } else {
        node_tags_.insert(int(int32()));
        skip_reals(3);
      }
    }
  }
  void node2(long long tag) {
    if (!node_tags_.count(int(tag)))
      throw Refused{"$Elements names node " + std::to_string(int(tag)) + ", which $Nodes does not have"};
  }

  void elements2() {
    // Gmsh does not check that this line holds a number, and goes on with an uninitialised
    // count (an input that ran out of memory under the fuzzer).
    const long long total = count_line("$Elements");
    if (!binary_) {
      for (long long e = 0; e < total; ++e) {
        int32();
        const long long type = int32(), tags = int32();
        fits(std::uint64_t(std::max(0LL, tags)), 1, "$Elements", "tags of an element");
        skip_integers(std::uint64_t(std::max(0LL, tags)));
        long long nodes = (long long)nodes_of(type);
        if (nodes == 0) {  // a polygon or polyhedron gives its number of nodes: an array of it
          nodes = int32();
          fits_signed(nodes, "$Elements", "nodes of an element");
        }
        for (long long k = 0; k < nodes; ++k) node2(int32());
      }
      return;
    }
    for (long long read = 0; read < total;) {  // blocks: type, elements, tags, then the elements
      const long long type = raw<std::int32_t>(), n = raw<std::int32_t>(), tags = raw<std::int32_t>();
      // Gmsh reads the nodes after the tags: fewer than none would put them before its array.
      fits_signed(tags, "$Elements", "tags of an element");
      const std::uint64_t nodes = nodes_of(type), per_element = 1 + std::uint64_t(tags) + nodes;
      fits(per_element, 4, "$Elements", "numbers per element");  // allocated even for no elements
      if (n > 0) {
        fits(std::uint64_t(n), 4 * per_element, "$Elements", "elements in a block");
        for (long long e = 0; e < n; ++e) {  // the tag and the tags, then the nodes
          skip_bytes(4 * (1 + std::uint64_t(tags)));
          for (std::uint64_t k = 0; k < nodes; ++k) node2(raw<std::int32_t>());
        }
      }
      read += n;
    }
  }

  std::string_view b_;
  std::size_t p_ = 0;
  std::unordered_set<int> node_tags_;  // MSH 2
  double version_ = 0;
  bool format_seen_ = false, msh4_ = false, binary_ = false, swap_ = false;
};

}  // namespace

std::string msh_count_problem(std::string_view file) { return Walk(file).problem(); }

}  // namespace valvefsi::mesh
