#include "apps/io/pvd_collection.hpp"

#include "apps/io/atomic_file.hpp"
#include "apps/io/number_format.hpp"
#include "apps/io/xml_escape.hpp"

#include <sstream>

namespace valvefsi::io {
PvdCollection::PvdCollection(std::filesystem::path path) : path_(std::move(path)) { write(); }

void PvdCollection::add(double time, const std::string& vtu_file) {
  steps_.emplace_back(time, vtu_file);
  write();
}

std::string PvdCollection::text() const {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  for (const auto& [t, file] : steps_)
    o << "    <DataSet timestep=\"" << format_number(t, 17) << "\" group=\"\" part=\"0\" file=\""
      << xml_escape(file) << "\"/>\n";
  o << "  </Collection>\n"
    << "</VTKFile>\n";
  return o.str();
}

void PvdCollection::write() const { write_file_atomically(path_, text()); }

}  // namespace valvefsi::io
