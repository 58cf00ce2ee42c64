/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_mesh_io.cpp
 * The mesh files: double coordinates written and read back exactly, float meshes written
 * as PCL's writers wrote them, other fields kept, every byte checked on a full disk, and
 * the loaders' guards against headers that declare more than the file holds, face indices
 * out of range and non-finite vertices. */
#include <pcl_sgc/point_io.h>
#include <pcl/common/io.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"
#include "util/float_rounding.h"
#include "scratch_directory.h"

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>

namespace pcl {
namespace sgc {
namespace test {
namespace {

namespace fs = std::filesystem;

class MeshIo : public ScratchDirectoryTest {};

/** The icosphere moved to UTM-like coordinates, where float keeps half metres. */
TriangleMesh
utmSphere()
{
  TriangleMesh mesh = icosphere(2);
  for (Eigen::Vector3d& p : mesh.vertices)
    p = p * 10.0 + Eigen::Vector3d(512345.123456789, 4212345.987654321, 123.456789012);
  return mesh;
}

const pcl::PCLPointField*
field(const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  for (const pcl::PCLPointField& f : cloud.fields)
    if (f.name == name)
      return &f;
  return nullptr;
}

/** A float mesh cloud with normals, a packed rgb colour and an intensity per vertex, as
 * pcl::SmartGrowingCells<PointXYZRGBNormal-like types> gives it. */
pcl::PolygonMesh
colouredMesh()
{
  const TriangleMesh sphere = icosphere(1);
  pcl::PointCloud<pcl::PointXYZRGBNormal> points;
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i) {
    pcl::PointXYZRGBNormal p;
    p.getVector3fMap() = sphere.vertices[i].cast<float>();
    p.getNormalVector3fMap() = sphere.normals[i].cast<float>();
    p.r = static_cast<std::uint8_t>(i * 7);
    p.g = static_cast<std::uint8_t>(255 - i);
    p.b = 42;
    points.push_back(p);
  }
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(points, mesh.cloud);
  for (const Triangle& t : sphere.triangles) {
    pcl::Vertices polygon;
    polygon.vertices.assign(t.begin(), t.end());
    mesh.polygons.push_back(polygon);
  }
  return mesh;
}

/** The same vertices bit for bit, and the same faces. */
void
expectSameMesh(const TriangleMesh& expected, const TriangleMesh& actual, const std::string& what)
{
  ASSERT_EQ(actual.vertices.size(), expected.vertices.size()) << what;
  for (std::size_t i = 0; i < actual.vertices.size(); ++i)
    ASSERT_EQ(actual.vertices[i], expected.vertices[i]) << what << ", vertex " << i;
  EXPECT_EQ(actual.triangles, expected.triangles) << what;
}

TEST(MeshConversion, ToPolygonMeshKeepsDoubleCoordinatesOnRequest)
{
  const TriangleMesh mesh = utmSphere();
  const pcl::PolygonMesh as_double = toPolygonMesh(mesh, pcl::PCLPointField::FLOAT64);
  ASSERT_NE(field(as_double.cloud, "x"), nullptr);
  EXPECT_EQ(field(as_double.cloud, "x")->datatype, pcl::PCLPointField::FLOAT64);
  EXPECT_EQ(field(as_double.cloud, "normal_x")->datatype, pcl::PCLPointField::FLOAT32);
  TriangleMesh back;
  std::string error;
  ASSERT_TRUE(toTriangleMesh(as_double, back, error)) << error;
  expectSameMesh(mesh, back, "FLOAT64 cloud");
  EXPECT_EQ(field(toPolygonMesh(mesh).cloud, "x")->datatype, pcl::PCLPointField::FLOAT32);
}

TEST_F(MeshIo, DoubleCoordinatesRoundTripExactly)
{
  const TriangleMesh mesh = utmSphere();
  const pcl::PolygonMesh polygon_mesh = toPolygonMesh(mesh, pcl::PCLPointField::FLOAT64);
  for (const char* name : {"m.ply", "m.obj", "m.vtk"}) {
    std::string error;
    ASSERT_TRUE(savePolygonMesh(path(name), polygon_mesh, error)) << error;
    if (std::string(name) == "m.vtk" && !kVtkReadersUsable)
      continue;
    pcl::PolygonMesh loaded;
    ASSERT_TRUE(loadPolygonMesh(path(name), loaded, error)) << error;
    EXPECT_EQ(field(loaded.cloud, "x")->datatype, pcl::PCLPointField::FLOAT64) << name;
    TriangleMesh back;
    ASSERT_TRUE(toTriangleMesh(loaded, back, error)) << error;
    expectSameMesh(mesh, back, name);
  }
  EXPECT_NE(fileBytes("m.ply").find("property double x\nproperty double y\nproperty double z\n"),
            std::string::npos);
  EXPECT_NE(fileBytes("m.vtk").find("POINTS 162 double"), std::string::npos);
}

TEST_F(MeshIo, DoublePlyLoadsInPclAndVtk)
{
  const TriangleMesh mesh = utmSphere();
  std::string error;
  ASSERT_TRUE(savePolygonMesh(path("m.ply"), toPolygonMesh(mesh, pcl::PCLPointField::FLOAT64),
                              error))
      << error;
  pcl::PolygonMesh pcl_mesh;
  ASSERT_EQ(pcl::io::loadPLYFile(path("m.ply"), pcl_mesh), 0);
  EXPECT_EQ(pcl_mesh.polygons.size(), mesh.triangles.size());
  ASSERT_NE(field(pcl_mesh.cloud, "normal_x"), nullptr); // nx, ny, nz as PCL names them
  if (!kVtkReadersUsable)
    return;
  auto reader = vtkSmartPointer<vtkPLYReader>::New();
  reader->SetFileName(path("m.ply").c_str());
  reader->Update();
  vtkPolyData* poly_data = reader->GetOutput();
  ASSERT_EQ(poly_data->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.vertices.size()));
  EXPECT_EQ(poly_data->GetNumberOfPolys(), static_cast<vtkIdType>(mesh.triangles.size()));
  // vtkPLYReader reads the points (of any type) as float.
  double p[3];
  poly_data->GetPoint(5, p);
  EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - mesh.vertices[5]).norm(), 0.5);
}

TEST_F(MeshIo, FloatMeshesAreWrittenAsPclWroteThem)
{
  const pcl::PolygonMesh mesh = colouredMesh();
  std::string error;
  ASSERT_TRUE(savePolygonMesh(path("ours.ply"), mesh, error)) << error;
  ASSERT_EQ(pcl::io::savePLYFileBinary(path("pcl.ply"), mesh), 0);
  ASSERT_TRUE(savePolygonMesh(path("ours.obj"), mesh, error)) << error;
  ASSERT_EQ(pcl::io::saveOBJFile(path("pcl.obj"), mesh, 9), 0);
  for (const char* format : {"ply", "obj"}) {
    TriangleMesh ours, theirs;
    ASSERT_TRUE(loadTriangleMesh(path(std::string("ours.") + format), ours, error)) << error;
    ASSERT_TRUE(loadTriangleMesh(path(std::string("pcl.") + format), theirs, error)) << error;
    expectSameMesh(theirs, ours, format);
    ASSERT_EQ(ours.normals.size(), theirs.normals.size()) << format;
    for (std::size_t i = 0; i < ours.normals.size(); ++i)
      ASSERT_EQ(ours.normals[i], theirs.normals[i]) << format << ", normal " << i;
  }
  // PCL's own reader sees the same vertex records (x, y, z, normals, colour) in both PLYs.
  pcl::PolygonMesh ours, theirs;
  ASSERT_EQ(pcl::io::loadPLYFile(path("ours.ply"), ours), 0);
  ASSERT_EQ(pcl::io::loadPLYFile(path("pcl.ply"), theirs), 0);
  pcl::PointCloud<pcl::PointXYZRGBNormal> a, b;
  pcl::fromPCLPointCloud2(ours.cloud, a);
  pcl::fromPCLPointCloud2(theirs.cloud, b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].getVector3fMap(), b[i].getVector3fMap()) << i;
    EXPECT_EQ(a[i].getNormalVector3fMap(), b[i].getNormalVector3fMap()) << i;
    EXPECT_EQ(a[i].rgba, b[i].rgba) << i;
  }
  ASSERT_EQ(ours.polygons.size(), theirs.polygons.size());
  for (std::size_t f = 0; f < ours.polygons.size(); ++f)
    EXPECT_EQ(ours.polygons[f].vertices, theirs.polygons[f].vertices) << f;
}

TEST_F(MeshIo, IntensityAndAlphaSurviveInPly)
{
  const TriangleMesh sphere = icosphere(0);
  pcl::PointCloud<pcl::PointXYZI> points;
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i) {
    pcl::PointXYZI p;
    p.getVector3fMap() = sphere.vertices[i].cast<float>();
    p.intensity = 0.25f * static_cast<float>(i);
    points.push_back(p);
  }
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(points, mesh.cloud);
  std::string error;
  ASSERT_TRUE(savePolygonMesh(path("i.ply"), mesh, error)) << error;
  pcl::PolygonMesh back;
  ASSERT_EQ(pcl::io::loadPLYFile(path("i.ply"), back), 0);
  pcl::PointCloud<pcl::PointXYZI> read;
  pcl::fromPCLPointCloud2(back.cloud, read);
  ASSERT_EQ(read.size(), points.size());
  for (std::size_t i = 0; i < read.size(); ++i)
    EXPECT_EQ(read[i].intensity, points[i].intensity) << i;

  pcl::PointCloud<pcl::PointXYZRGBA> coloured;
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i) {
    pcl::PointXYZRGBA p;
    p.getVector3fMap() = sphere.vertices[i].cast<float>();
    p.r = 10;
    p.g = 20;
    p.b = 30;
    p.a = static_cast<std::uint8_t>(100 + i);
    coloured.push_back(p);
  }
  pcl::toPCLPointCloud2(coloured, mesh.cloud);
  ASSERT_TRUE(savePolygonMesh(path("a.ply"), mesh, error)) << error;
  EXPECT_NE(fileBytes("a.ply").find("property uchar blue\nproperty uchar alpha\n"),
            std::string::npos);
  ASSERT_EQ(pcl::io::loadPLYFile(path("a.ply"), back), 0);
  pcl::PointCloud<pcl::PointXYZRGBA> read_coloured;
  pcl::fromPCLPointCloud2(back.cloud, read_coloured);
  ASSERT_EQ(read_coloured.size(), coloured.size());
  for (std::size_t i = 0; i < coloured.size(); ++i)
    EXPECT_EQ(read_coloured[i].rgba, coloured[i].rgba) << i;
}

TEST_F(MeshIo, StlWarnsButWritesFloat)
{
  const TriangleMesh mesh = utmSphere();
  std::string error;
  ASSERT_TRUE(savePolygonMesh(path("m.stl"), toPolygonMesh(mesh, pcl::PCLPointField::FLOAT64),
                              error))
      << error;
  if (!kVtkReadersUsable)
    return;
  TriangleMesh back;
  ASSERT_TRUE(loadTriangleMesh(path("m.stl"), back, error)) << error;
  ASSERT_FALSE(back.vertices.empty());
  const Eigen::Vector3d& first = mesh.vertices[mesh.triangles[0][0]];
  EXPECT_EQ(back.vertices[back.triangles[0][0]], roundedToFloat(first));
}

TEST_F(MeshIo, ObjHeaderDoesNotNameTheTemporaryFile)
{
  std::string error;
  ASSERT_TRUE(savePolygonMesh(path("m.obj"), toPolygonMesh(icosphere(0)), error)) << error;
  const std::string text = fileBytes("m.obj");
  EXPECT_EQ(text.find(".tmp-"), std::string::npos) << text.substr(0, 200);
  EXPECT_EQ(text.find(dir_.string()), std::string::npos) << text.substr(0, 200);
}

/** RLIMIT_FSIZE for the scope of one test (the write that crosses it fails with EFBIG
 * instead of raising SIGXFSZ, which is ignored meanwhile): a full disk without root. */
class FileSizeLimit {
public:
  explicit FileSizeLimit(rlim_t bytes)
  {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = saved_;
    limited.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limited);
  }
  ~FileSizeLimit()
  {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_handler_);
  }

private:
  rlimit saved_{};
  void (*previous_handler_)(int) = nullptr;
};

TEST_F(MeshIo, FullDiskKeepsTheExistingFile)
{
  const pcl::PolygonMesh mesh = toPolygonMesh(icosphere(4)); // 2562 vertices, 5120 faces
  for (const char* name : {"m.ply", "m.obj", "m.vtk", "m.stl"}) {
    writeText(name, "the previous, good mesh");
    std::string error;
    {
      const FileSizeLimit limit(20000);
      EXPECT_FALSE(savePolygonMesh(path(name), mesh, error)) << name;
    }
    EXPECT_EQ(fileBytes(name), "the previous, good mesh") << name;
    EXPECT_FALSE(error.empty()) << name;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_EQ(entryCount(), 4u); // no temporary file left behind
}

TEST_F(MeshIo, HeadersDeclaringMoreThanTheFileAreRejected)
{
  const std::string triangle_ply_body =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  // PCL sizes its vertex buffer by the obj_info grid: 300,000,000 points of 12 bytes.
  writeText("grid.ply",
            "ply\nformat ascii 1.0\nobj_info num_cols 300000000\nobj_info num_rows 1\n" +
                triangle_ply_body);
  // Found by fuzzing: after the vertex element, num_cols alone resizes the grid.
  writeText("cols.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nobj_info num_cols 300000000\n" +
                triangle_ply_body.substr(triangle_ply_body.find("property float x")));
  writeText("points.vtk",
            "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1000000000 float\n"
            "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n");
  writeText("cells.vtk",
            "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
            "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4000000000\n3 0 1 2\n");
  writeText("data.vtk",
            "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
            "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\nPOINT_DATA 900000000\n"
            "NORMALS n float\n0 0 1 0 0 1 0 0 1\n");
  // Found in review: PCL skips an obj_info line without a value, the guard read it as 0.
  writeText("valueless.ply",
            "ply\nformat ascii 1.0\nobj_info num_cols 30000\nobj_info num_cols\n"
            "obj_info num_rows 30000\n" +
                triangle_ply_body);
  for (const char* name :
       {"grid.ply", "cols.ply", "valueless.ply", "points.vtk", "cells.vtk", "data.vtk"}) {
    pcl::PolygonMesh mesh;
    std::string error;
    EXPECT_FALSE(loadPolygonMesh(path(name), mesh, error)) << name;
    EXPECT_NE(error.find("declares"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  // The same files with honest counts load.
  writeText("grid_ok.ply",
            "ply\nformat ascii 1.0\nobj_info num_cols 3\nobj_info num_rows 1\n" +
                triangle_ply_body);
  writeText("ok.vtk",
            "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
            "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\n"
            "NORMALS n float\n0 0 1 0 0 1 0 0 1\n");
  for (const char* name : {"grid_ok.ply", "ok.vtk"}) {
    if (std::string(name) == "ok.vtk" && !kVtkReadersUsable)
      continue;
    TriangleMesh mesh;
    std::string error;
    EXPECT_TRUE(loadTriangleMesh(path(name), mesh, error)) << error;
    EXPECT_EQ(mesh.triangles.size(), 1u) << name;
  }
}

TEST_F(MeshIo, FaceIndicesOutOfRangeAreRejectedByTheLoader)
{
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  writeText("big.obj", vertices + "f 1 2 100000000000000000000\n");
  writeText("far.obj", vertices + "f 1 2 4\n");
  writeText("back.obj", vertices + "f 1 2 -4\n");
  writeText("zero.obj", vertices + "f 0 1 2\n");
  writeText("bad.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n");
  writeText("bad.vtk",
            "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
            "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 7\n");
  for (const char* name : {"big.obj", "far.obj", "back.obj", "zero.obj", "bad.ply", "bad.vtk"}) {
    if (std::string(name) == "bad.vtk" && !kVtkReadersUsable)
      continue;
    pcl::PolygonMesh mesh;
    std::string error;
    EXPECT_FALSE(loadPolygonMesh(path(name), mesh, error)) << name;
    EXPECT_EQ(error.rfind(path(name) + ": ", 0), 0u) << error;
  }
  // Relative indices and the v/t/n forms are valid.
  writeText("ok.obj", vertices + "vt 0 0\nvn 0 0 1\nf -3/1/1 2/1/1 3//1\n");
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(loadTriangleMesh(path("ok.obj"), mesh, error)) << error;
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST_F(MeshIo, NonFiniteVerticesAreRejected)
{
  writeText("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  writeText("inf.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n");
  for (const char* name : {"nan.obj", "inf.ply"}) {
    TriangleMesh mesh;
    std::string error;
    EXPECT_FALSE(loadTriangleMesh(path(name), mesh, error)) << name;
    EXPECT_NE(error.find("non-finite"), std::string::npos) << error;
  }
}

TEST_F(MeshIo, ObjCoordinatesStayFloatWhenAFloatHoldsThem)
{
  writeText("float.obj", "v 0.1 0.2 0.300000012\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeText("double.obj", "v 4200000.25 0.2 0.3\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE(loadPolygonMesh(path("float.obj"), mesh, error)) << error;
  EXPECT_EQ(field(mesh.cloud, "x")->datatype, pcl::PCLPointField::FLOAT32);
  ASSERT_TRUE(loadPolygonMesh(path("double.obj"), mesh, error)) << error;
  EXPECT_EQ(field(mesh.cloud, "x")->datatype, pcl::PCLPointField::FLOAT64);
  TriangleMesh triangles;
  ASSERT_TRUE(toTriangleMesh(mesh, triangles, error)) << error;
  EXPECT_EQ(triangles.vertices[0].x(), 4200000.25);
}

// Found in review: "f 1//3 2//1 3//2" gives each corner another vertex's normal; taking
// vn i as the normal of v i permuted them. Per-corner normals are left out.
TEST_F(MeshIo, ObjNormalsPerCornerAreNotTakenAsVertexNormals)
{
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 1 0\nvn 0 0 1\n";
  writeText("per_vertex.obj", vertices + "f 1//1 2//2 3//3\n");
  writeText("per_corner.obj", vertices + "f 1//3 2//1 3//2\n");
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(loadTriangleMesh(path("per_vertex.obj"), mesh, error)) << error;
  ASSERT_EQ(mesh.normals.size(), 3u);
  EXPECT_EQ(mesh.normals[0], Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(loadTriangleMesh(path("per_corner.obj"), mesh, error)) << error;
  EXPECT_TRUE(mesh.normals.empty());
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST_F(MeshIo, WritingAnIndexOutOfRangeIsRefused)
{
  pcl::PolygonMesh mesh = toPolygonMesh(icosphere(0));
  mesh.polygons[3].vertices[1] = 12;
  for (const char* name : {"m.ply", "m.obj", "m.vtk", "m.stl"}) {
    std::string error;
    EXPECT_FALSE(savePolygonMesh(path(name), mesh, error)) << name;
    EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  }
  EXPECT_EQ(entryCount(), 0u);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
