#pragma once
// Gmsh is one global library state: initialize/finalize, options and the "current model"
// are process-wide. These guards make that state safe to use from scoped code.

#include "mesh/mesh.hpp"

#include <functional>
#include <stdexcept>
#include <string>

namespace valvefsi::mesh {

// Holds Gmsh initialized for its lifetime. Sessions may be created one after another or
// nested (only the outermost one initializes/finalizes); a process-wide recursive mutex is
// held while any session lives, so two threads never drive Gmsh at the same time.
// Gmsh's terminal output is off unless the environment variable VALVEFSI_GMSH_VERBOSE is set.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

// Sets a Gmsh option for a scope and restores its old value afterwards: options are
// global, so a mesher must not leave them changed for the caller's later meshes.
class ScopedOption {
 public:
  ScopedOption(const std::string& name, double value);
  ~ScopedOption();
  ScopedOption(const ScopedOption&) = delete;
  ScopedOption& operator=(const ScopedOption&) = delete;

 private:
  std::string name_;
  double old_ = 0;
};

// Meshes the current model's surfaces with the background size field alone (no point,
// curvature or boundary-extension sizes; Frontal-Delaunay), then raises the mesh to order
// 2, which on OCC geometry puts the mid nodes on the true curves: curved elements.
void generate_curved_triangles_from_fields();

// A fresh, current Gmsh model that is removed again when the scope ends, also on errors,
// so a failed read never leaks half a model into the next operation. Needs a live session.
class GmshModel {
 public:
  explicit GmshModel(const std::string& name);
  ~GmshModel();
  GmshModel(const GmshModel&) = delete;
  GmshModel& operator=(const GmshModel&) = delete;
};

// Call only inside a catch block: the reason of the exception in flight, as one line.
// Gmsh 4.8 throws non-std types, so this also consults Gmsh's last logged error.
std::string gmsh_error_message();

// `build` (geometry, physical groups, size fields, meshing) runs in a session and a fresh model
// named "valvefsi_<what>"; std::runtime_error passes through, Gmsh's own errors become
// "<what>: Gmsh failed (<reason>)"; then `extract()` reads the model's mesh out.
template <class Extract>
auto with_gmsh_model(const std::string& what, const std::function<void()>& build, Extract&& extract) {
  GmshSession session;
  GmshModel model("valvefsi_" + what);
  try {
    build();
  } catch (const std::runtime_error&) {
    throw;
  } catch (...) {
    throw std::runtime_error(what + ": Gmsh failed (" + gmsh_error_message() + ")");
  }
  return extract();
}

// A generated 2D mesh (with_gmsh_model, then mesh_from_gmsh_model).
Mesh mesh_with_gmsh(const std::string& what, const std::function<void()>& build);

}  // namespace valvefsi::mesh
