#pragma once
// The monolithic unknown vector as a list of named blocks with an offset table
// (velocity, pressure, and later mesh motion, hinge angles, beam unknowns).

#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::fem {

class BlockLayout {
 public:
  // Appends a block; returns its offset.
  int add(const std::string& name, int size) {
    blocks_.push_back({name, total_, size});
    total_ += size;
    return blocks_.back().offset;
  }
  int offset(const std::string& name) const { return find(name).offset; }
  int size(const std::string& name) const { return find(name).size; }
  int total() const { return total_; }

 private:
  struct Block {
    std::string name;
    int offset, size;
  };
  const Block& find(const std::string& name) const {
    for (const auto& b : blocks_)
      if (b.name == name) return b;
    throw std::logic_error("BlockLayout: no block named '" + name + "'");
  }
  std::vector<Block> blocks_;
  int total_ = 0;
};

}  // namespace valvefsi::fem
