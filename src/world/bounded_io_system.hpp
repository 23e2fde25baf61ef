// The files assimp may open while it reads a mesh: the mesh itself and whatever it names (an
// OBJ's material library, a Collada file's references), each only when it is a regular file of
// at most kMaxMeshFileBytes. assimp opens those on its own, so the check on the mesh file alone
// would let an `mtllib` that names a FIFO block open() for ever. Internal to src/world.
#pragma once

#include <assimp/DefaultIOSystem.h>

#include <string>
#include <vector>

namespace centric::mesh_detail {

class BoundedIOSystem : public Assimp::DefaultIOSystem {
 public:
  /// False for anything that is not a regular file within the bound (assimp then treats it as
  /// missing: a material library it cannot find leaves the geometry as it is).
  bool Exists(const char* file) const override;
  /// The file opened for reading when it passes Exists' rule, checked again on the open file
  /// (it may have been swapped since); null otherwise, and for any mode that writes.
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;

  /// The files refused so far, each as "path: reason", for the caller's message.
  const std::vector<std::string>& refused() const { return refused_; }

 private:
  std::vector<std::string> refused_;
};

}  // namespace centric::mesh_detail
