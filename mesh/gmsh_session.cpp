#include "mesh/gmsh_session.hpp"

#include "mesh/msh_reader.hpp"

#include <gmsh.h>

#include <cstdlib>
#include <exception>
#include <mutex>

namespace valvefsi::mesh {

namespace {
std::recursive_mutex& gmsh_mutex() {
  static std::recursive_mutex m;
  return m;
}
int depth = 0;  // live sessions; guarded by gmsh_mutex()

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
}  // namespace

GmshSession::GmshSession() {
  gmsh_mutex().lock();
  if (depth == 0) {
    try {
      // No config files: a user's ~/.gmshrc must not change the meshes we produce.
      gmsh::initialize(0, nullptr, false);
      gmsh::option::setNumber("General.Terminal", std::getenv("VALVEFSI_GMSH_VERBOSE") ? 1 : 0);
      // Gmsh 4.8 keeps its error count through finalize and initialize, and setOrder does
      // nothing while it is nonzero: after one file Gmsh failed to read, every later .msh read
      // in the process stayed linear ("mesh has no triangles"; found by the fuzzing's coverage
      // report). clear() starts the count again (quietly, once the terminal is off).
      gmsh::clear();
    } catch (...) {
      gmsh_mutex().unlock();
      throw;
    }
  }
  ++depth;
}

GmshSession::~GmshSession() {
  if (--depth == 0) {
    try {
      gmsh::finalize();
    } catch (...) {  // a destructor must not throw; finalize failing leaves nothing to undo
    }
  }
  gmsh_mutex().unlock();
}

GmshModel::GmshModel(const std::string& name) { gmsh::model::add(name); }

GmshModel::~GmshModel() {
  try {
    gmsh::model::remove();
  } catch (...) {  // nothing sensible to do in a destructor
  }
}

std::string gmsh_error_message() {
  std::string thrown;
  try {
    throw;
  } catch (const std::exception& e) {
    thrown = e.what();
  } catch (const std::string& s) {
    thrown = s;
  } catch (const char* s) {
    thrown = s ? s : "";
  } catch (...) {
  }
  if (!thrown.empty()) return one_line(thrown);
  std::string logged;
  try {
    gmsh::logger::getLastError(logged);
  } catch (...) {
  }
  return logged.empty() ? "unknown Gmsh error" : one_line(logged);
}

ScopedOption::ScopedOption(const std::string& name, double value) : name_(name) {
  gmsh::option::getNumber(name_, old_);
  gmsh::option::setNumber(name_, value);
}

ScopedOption::~ScopedOption() {
  try {
    gmsh::option::setNumber(name_, old_);
  } catch (...) {  // a destructor must not throw; the option stays as it was set
  }
}

void generate_curved_triangles_from_fields() {
  ScopedOption from_points("Mesh.MeshSizeFromPoints", 0);
  ScopedOption from_curvature("Mesh.MeshSizeFromCurvature", 0);
  ScopedOption extend("Mesh.MeshSizeExtendFromBoundary", 0);
  ScopedOption algorithm("Mesh.Algorithm", 6);  // Frontal-Delaunay: well-shaped triangles
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(2);
}

Mesh mesh_with_gmsh(const std::string& what, const std::function<void()>& build) {
  return with_gmsh_model(what, build, [&] { return mesh_from_gmsh_model(what); });
}

}  // namespace valvefsi::mesh
