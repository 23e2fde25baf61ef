// Mesh files read into TriangleMeshes: STL (binary, ASCII), OBJ, Collada with its unit and up
// axis; scale; the cache; and the errors for files that cannot be used. Every file is written by
// the test itself.
#include "centric/world/mesh_cache.hpp"
#include "centric/world/triangle_mesh.hpp"
#include "support/mesh_files.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>
#include <vector>

namespace centric {
namespace {

using test_support::throws;

// Sizes a float holds exactly, so that STL's 32-bit floats give them back to 1e-9.
const Eigen::Vector3d kSize(0.5, 0.25, 0.125);

void expect_box_bounds(const TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tol = 1e-9) {
  ASSERT_EQ(m.vertices.size(), 8u);  // shared corners merged
  ASSERT_EQ(m.triangles.size(), 12u);
  const auto b = m.bounds();
  EXPECT_LT((b[0] - lo).norm(), tol) << b[0].transpose();
  EXPECT_LT((b[1] - hi).norm(), tol) << b[1].transpose();
}

TEST(MeshFile, BinaryAndAsciiStlAndObjGiveTheBox) {
  test_support::TempDir dir;
  const TriangleMesh box = test_support::box_mesh(kSize);
  test_support::write_stl_binary(dir.file("box.stl"), box);
  test_support::write_stl_ascii(dir.file("box_ascii.STL"), box);
  test_support::write_obj(dir.file("box.obj"), box);
  for (const char* name : {"box.stl", "box_ascii.STL", "box.obj"}) {
    SCOPED_TRACE(name);
    expect_box_bounds(read_mesh_file(dir.file(name)), -0.5 * kSize, 0.5 * kSize);
  }
}

TEST(MeshFile, ObjQuadsAreSplitIntoTriangles) {
  test_support::TempDir dir;
  std::ofstream(dir.file("quad.obj")) << "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nv 0 0 3\nf 1 2 3 4\nf 1 2 5\n";
  const TriangleMesh m = read_mesh_file(dir.file("quad.obj"));
  EXPECT_EQ(m.vertices.size(), 5u);
  EXPECT_EQ(m.triangles.size(), 3u);
  EXPECT_LT((m.bounds()[1] - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
}

TEST(MeshFile, ColladaUnitsAreAppliedAndItsUpAxisHonoured) {
  test_support::TempDir dir;
  // Quarter metres, z up: the same box in metres, axes as written (exact: 0.25 is a power of two).
  TriangleMesh quarters = test_support::box_mesh(4.0 * kSize);
  for (auto& v : quarters.vertices) v += Eigen::Vector3d(1, 2, 3);
  test_support::write_dae(dir.file("q_z.dae"), quarters, 0.25, "Z_UP");
  const Eigen::Vector3d shift(0.25, 0.5, 0.75);
  const Eigen::Vector3d lo = shift - 0.5 * kSize, hi = shift + 0.5 * kSize;
  expect_box_bounds(read_mesh_file(dir.file("q_z.dae")), lo, hi);
  // Y up: the file's y is centric's z, its z is centric's -y (a rotation, x unchanged).
  test_support::write_dae(dir.file("q_y.dae"), quarters, 0.25, "Y_UP");
  expect_box_bounds(read_mesh_file(dir.file("q_y.dae")), Eigen::Vector3d(lo.x(), -hi.z(), lo.y()),
                    Eigen::Vector3d(hi.x(), -lo.z(), hi.y()));
  // Millimetres: assimp keeps coordinates as 32-bit floats and applies the unit in them, so to
  // a float's precision (1e-7 relative).
  TriangleMesh mm = test_support::box_mesh(1000.0 * kSize);
  for (auto& v : mm.vertices) v += Eigen::Vector3d(250, 500, 750);
  test_support::write_dae(dir.file("mm.dae"), mm, 0.001, "Z_UP");
  expect_box_bounds(read_mesh_file(dir.file("mm.dae")), lo, hi, 1e-7);
}

TEST(MeshFile, ScaleIsAppliedPerAxisAndAMirrorKeepsTrianglesOutwards) {
  test_support::TempDir dir;
  test_support::write_stl_binary(dir.file("box.stl"), test_support::box_mesh(kSize));
  const TriangleMesh m = load_mesh(Mesh{dir.file("box.stl"), {2.0, 3.0, 0.5}});
  const Eigen::Vector3d half = 0.5 * kSize.cwiseProduct(Eigen::Vector3d(2.0, 3.0, 0.5));
  expect_box_bounds(m, -half, half);
  const auto outwards = [](const TriangleMesh& mesh) {
    int n = 0;
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
      const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
      n += (b - a).cross(c - a).dot(a + b + c) > 0.0;
    }
    return n;
  };
  EXPECT_EQ(outwards(m), 12);
  EXPECT_EQ(outwards(load_mesh(Mesh{dir.file("box.stl"), {-1.0, 1.0, 1.0}})), 12);
  EXPECT_TRUE(throws<InvalidArgument>([&] { load_mesh(Mesh{dir.file("box.stl"), {1.0, 0.0, 1.0}}); }, {"box.stl", "scale"}));
}

TEST(MeshFile, AFileUsedManyTimesIsReadOnceAndAgainWhenItChanges) {
  test_support::TempDir dir;
  const std::string path = dir.file("box.stl");
  test_support::write_stl_binary(path, test_support::box_mesh(kSize));
  MeshCache cache;
  std::vector<std::thread> threads;
  std::vector<std::shared_ptr<const TriangleMesh>> got(8);
  for (std::size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = cache.get(path); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache.reads(), 1u);
  for (const auto& g : got) EXPECT_EQ(g.get(), got.front().get());
  // Rewritten with another size (so its size and modification time change): read again.
  test_support::write_stl_ascii(path, test_support::box_mesh(2.0 * kSize));
  const auto again = cache.get(path);
  EXPECT_EQ(cache.reads(), 2u);
  EXPECT_LT((again->bounds()[1] - kSize).norm(), 1e-9);
}

TEST(MeshFile, FilesThatCannotBeUsedAreErrorsNamingThePathTried) {
  test_support::TempDir dir;
  const std::string missing = dir.file("nowhere/link1.stl");
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(missing); }, {missing, "no such file"}));
  // A folder named like a mesh is not one; a file over the size limit is refused unread.
  std::filesystem::create_directories(dir.file("folder.stl"));
  std::ofstream(dir.file("big.stl")) << "solid big\n";
  std::filesystem::resize_file(dir.file("big.stl"), kMaxMeshFileBytes + 1);  // sparse: nothing written
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("folder.stl")); },
                                    {dir.file("folder.stl"), "not a regular file"}));
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("big.stl")); },
                                    {dir.file("big.stl"), "larger than the limit of 268435456 bytes"}));
  std::ofstream(dir.file("empty.stl")).flush();
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("empty.stl")); }, {dir.file("empty.stl"), "cannot be read"}));
  std::ofstream(dir.file("garbage.stl")) << "this is not a mesh\n";
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("garbage.stl")); }, {dir.file("garbage.stl")}));
  std::ofstream(dir.file("garbage.dae")) << "<COLLADA><broken";
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("garbage.dae")); }, {dir.file("garbage.dae")}));
  std::ofstream(dir.file("points.obj")) << "v 0 0 0\nv 1 0 0\n";
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("points.obj")); }, {dir.file("points.obj")}));
  std::ofstream(dir.file("part.ply")) << "ply\n";
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("part.ply")); }, {dir.file("part.ply"), "'.ply'"}));
  EXPECT_TRUE(throws<MeshFileError>([&] { load_mesh(Mesh{missing, Eigen::Vector3d::Ones()}); }, {missing}));
  try {
    read_mesh_file(missing);
  } catch (const MeshFileError& e) {
    EXPECT_EQ(e.path(), missing);  // for the caller's "file:line: ..." message
    EXPECT_EQ(e.reason(), "no such file");
  }
}

// The mesh of read_mesh_file(path) read within 10 s: a read that blocks (a FIFO opened for
// reading waits for a writer, and cannot be interrupted) ends the program.
TriangleMesh read_within_10s(const std::string& path) {
  auto result = std::async(std::launch::async, [&] { return read_mesh_file(path); });
  if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "read_mesh_file(%s) still runs after 10 s\n", path.c_str());
    std::_Exit(EXIT_FAILURE);
  }
  return result.get();
}

// An OBJ whose first line names a material library: the box's geometry is read whatever that
// library is, and a FIFO, a device or a folder named there is never opened (a FIFO would block).
TEST(MeshFile, AMaterialLibraryThatIsNotARegularFileIsNotOpenedAndTheGeometryIsRead) {
  test_support::TempDir dir;
  ASSERT_EQ(::mkfifo(dir.file("fifo.mtl").c_str(), 0600), 0);
  std::filesystem::create_directories(dir.file("folder.mtl"));
  test_support::write_obj(dir.file("plain.obj"), test_support::box_mesh(kSize));
  std::stringstream body;
  body << std::ifstream(dir.file("plain.obj")).rdbuf();
  for (const char* library : {"fifo.mtl", "/dev/zero", "folder.mtl", "missing.mtl"}) {
    SCOPED_TRACE(library);
    const std::string path = dir.file("box.obj");
    std::ofstream(path) << "mtllib " << library << "\n" << body.str();
    expect_box_bounds(read_within_10s(path), -0.5 * kSize, 0.5 * kSize);
  }
}

TEST(MeshFile, ASymbolicLinkLoopOrADanglingLinkSaysSo) {
  test_support::TempDir dir;
  std::filesystem::create_symlink("b.stl", dir.file("a.stl"));
  std::filesystem::create_symlink("a.stl", dir.file("b.stl"));
  std::filesystem::create_symlink("gone.stl", dir.file("dangling.stl"));
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("a.stl")); },
                                    {dir.file("a.stl"), "a loop of symbolic links (Too many levels of symbolic links)"}));
  EXPECT_TRUE(throws<MeshFileError>([&] { read_mesh_file(dir.file("dangling.stl")); },
                                    {"no such file (a symbolic link to a file that does not exist)"}));
}

// A vertex at 1e38 is not a flat mesh but a coordinate beyond any cell: that is what is said,
// and the same holds for a mesh its scale makes larger than the bound.
TEST(MeshFile, AVertexBeyondTheCoordinateBoundIsRefusedWithItsPlace) {
  test_support::TempDir dir;
  TriangleMesh huge = test_support::box_mesh(kSize);
  huge.vertices[6] = Eigen::Vector3d(1e38, 1e38, -1e38);
  test_support::write_obj(dir.file("huge.obj"), huge);
  EXPECT_TRUE(throws<MeshFileError>([&] { load_mesh(Mesh{dir.file("huge.obj"), Eigen::Vector3d::Ones()}); },
                                    {dir.file("huge.obj"), "is at (1e+38, 1e+38, -1e+38) m, beyond the +-1000 m a "
                                                           "mesh's coordinates may have"}));
  test_support::write_obj(dir.file("box.obj"), test_support::box_mesh(kSize));  // corners at +-0.25 m in x
  EXPECT_NO_THROW(load_mesh(Mesh{dir.file("box.obj"), Eigen::Vector3d(4000, 1, 1)}));  // exactly 1000 m
  EXPECT_TRUE(throws<MeshFileError>([&] { load_mesh(Mesh{dir.file("box.obj"), Eigen::Vector3d(4004, 1, 1)}); },
                                    {"1001, ", ") m with the scale applied, beyond the +-1000 m"}));
}

}  // namespace
}  // namespace centric
