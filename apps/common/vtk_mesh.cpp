/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "vtk_mesh.h"

#include <pcl/common/io.h>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

namespace pcl {
namespace sgc {
namespace apps {

// Written here rather than with pcl::io::mesh2vtk, which reads x, y and z as FLOAT32 at their
// offsets whatever the field type and copies the polygons without checking their indices; a
// TriangleMesh has been read from any field type and its indices checked.
vtkSmartPointer<vtkPolyData>
toPolyData(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                           3 * static_cast<vtkIdType>(mesh.triangles.size()));
  for (const Triangle& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    triangles->InsertNextCell(3, ids);
  }
  auto poly_data = vtkSmartPointer<vtkPolyData>::New();
  poly_data->SetPoints(points);
  poly_data->SetPolys(triangles);
  return poly_data;
}

bool
addVertexColors(const pcl::PCLPointCloud2& cloud, vtkPolyData& poly_data)
{
  const pcl::PCLPointField* color = nullptr;
  for (const pcl::PCLPointField& field : cloud.fields)
    if ((field.name == "rgba" || field.name == "rgb") && color == nullptr &&
        pcl::getFieldSize(field.datatype) == 4)
      color = &field;
  const std::uint64_t count = std::uint64_t{cloud.width} * cloud.height;
  if (color == nullptr || count != static_cast<std::uint64_t>(poly_data.GetNumberOfPoints()) ||
      std::uint64_t{color->offset} + 4 > cloud.point_step ||
      cloud.data.size() < count * cloud.point_step)
    return false;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(count));
  for (std::uint64_t i = 0; i < count; ++i) {
    // pcl::RGB packs the colour as 0xAARRGGBB in a 32-bit word (float or uint32).
    std::uint32_t packed = 0;
    std::memcpy(&packed, &cloud.data[i * cloud.point_step + color->offset], sizeof(packed));
    const unsigned char rgb[3] = {static_cast<unsigned char>(packed >> 16),
                                  static_cast<unsigned char>(packed >> 8),
                                  static_cast<unsigned char>(packed)};
    colors->SetTypedTuple(static_cast<vtkIdType>(i), rgb);
  }
  poly_data.GetPointData()->SetScalars(colors);
  return true;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
