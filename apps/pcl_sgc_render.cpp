/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_render.cpp
 * Renders a triangle mesh (.ply, .vtk, .obj or .stl) offscreen to a PNG image with smooth
 * shading in its vertex colours (or one colour), an optional wireframe overlay and a camera
 * that frames the whole object or sits where a depth sensor's frame puts it (the origin,
 * looking along +z with y down). Meant for quick visual checks of reconstructions, e.g. in
 * reports or continuous integration.
 *
 * Debian's VTK needs an X server even for offscreen rendering, so without a display the tool
 * stops with exit code 2 and suggests xvfb-run instead of letting VTK abort the process.
 *
 * Exit codes: 0 success, 1 bad command line / unreadable input / unwritable output,
 * 2 no X display. */

#include "common/command_line.h"
#include "common/vtk_mesh.h"

#include <pcl_sgc/point_io.h>
#include <pcl/console/print.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLightKit.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace {

namespace apps = pcl::sgc::apps;
using pcl::console::print_error;
using pcl::console::print_info;

constexpr const char* kProgram = "pcl_sgc_render";
constexpr int kExitNoDisplay = 2;
constexpr int kMaxImageSide = 16384;

/** Fraction of the image (in its limiting direction) that the object should cover. */
constexpr double kFillFraction = 0.8;

/** Light clay / bone. */
constexpr std::array<double, 3> kDefaultColor{0.89, 0.85, 0.78};
/** Light grey-white. */
constexpr std::array<double, 3> kBackground{0.95, 0.95, 0.96};
constexpr std::array<double, 3> kEdgeColor{0.18, 0.18, 0.20};

const apps::OptionTable&
optionTable()
{
  static const apps::OptionTable table{
      {"-width", 1, "W", "image width in pixels (default 800)"},
      {"-height", 1, "H", "image height in pixels (default 600)"},
      {"-edges", 0, "", "draw the triangle edges as thin dark lines"},
      {"-view", 1, "VIEW",
       "object (default): the whole object, turned by -azimuth\n"
       "and -elevation; sensor: from the origin along +z with y\n"
       "down, as PCL's viewer shows a depth camera's frame"},
      {"-azimuth", 1, "DEG", "camera rotation about the view-up axis (default 30)"},
      {"-elevation", 1, "DEG", "camera rotation up over the object (default 20)"},
      {"-color", 1, "r,g,b",
       apps::format("surface colour, components in [0,1] or 0..255\n"
                    "(default: the vertex colours when the mesh has\n"
                    "rgb/rgba or red/green/blue, else %.2f,%.2f,%.2f)",
                    kDefaultColor[0],
                    kDefaultColor[1],
                    kDefaultColor[2])}};
  return table;
}

void
printHelp(const char* program)
{
  std::vector<apps::HelpRow> rows{
      {"MESH", "triangle mesh: .ply, .vtk, .obj or .stl"},
      {"OUT.png", "image to write (written to a temporary file, then renamed)"}};
  for (const apps::HelpRow& row : apps::helpRows(optionTable()))
    rows.push_back(row);
  print_info("Render a triangle mesh offscreen to a PNG image.\n"
             "Usage: %s MESH OUT.png [options]\n"
             "%s"
             "Needs an X display (Debian's VTK opens one even offscreen); without one use\n"
             "  xvfb-run -a %s MESH OUT.png\n",
             program,
             apps::helpRows(rows, 17).c_str(),
             program);
}

/** What the command line asks for. */
struct Options {
  std::string mesh_path;
  std::string output_path;
  int width = 800;
  int height = 600;
  double azimuth = 30.0;
  double elevation = 20.0;
  bool sensor_view = false;
  std::array<double, 3> color = kDefaultColor;
  bool color_given = false; ///< -color overrides the vertex colours
  bool edges = false;
};

bool
readImageSide(const apps::CommandLine& line, const char* option, int& value, std::string& error)
{
  double side = value;
  if (!line.readNumber(option, side, error))
    return false;
  if (side != std::floor(side) || side < 1 || side > kMaxImageSide) {
    error = std::string("option ") + option + " expects a whole number of pixels in [1, " +
            std::to_string(kMaxImageSide) + "]";
    return false;
  }
  value = static_cast<int>(side);
  return true;
}

/** Parses "r,g,b" with components in [0,1], or in 0..255 when any component exceeds 1. */
bool
readColor(const apps::CommandLine& line, std::array<double, 3>& color, std::string& error)
{
  if (!line.has("-color"))
    return true;
  const std::string& text = line.values("-color").front();
  std::array<double, 3> parsed{};
  std::size_t start = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t comma = text.find(',', start);
    const bool last = (k == 2);
    if (last != (comma == std::string::npos) ||
        !apps::toDouble(text.substr(start, last ? std::string::npos : comma - start),
                        parsed[k]) ||
        parsed[k] < 0.0) {
      error = "option -color expects r,g,b (three non-negative numbers), got '" + text + "'";
      return false;
    }
    start = comma + 1;
  }
  const double largest = *std::max_element(parsed.begin(), parsed.end());
  const double scale = largest > 1.0 ? 255.0 : 1.0;
  if (largest > 255.0) {
    error = "option -color: components must be in [0,1] or 0..255, got '" + text + "'";
    return false;
  }
  for (std::size_t k = 0; k < 3; ++k)
    color[k] = parsed[k] / scale;
  return true;
}

/** Parses -view; the camera angles belong to the object view only. */
bool
readView(const apps::CommandLine& line, bool& sensor_view, std::string& error)
{
  if (!line.has("-view"))
    return true;
  const std::string& view = line.values("-view").front();
  if (view != "object" && view != "sensor") {
    error = "option -view expects object or sensor, got '" + view + "'";
    return false;
  }
  sensor_view = view == "sensor";
  if (sensor_view && (line.has("-azimuth") || line.has("-elevation"))) {
    error = "-azimuth and -elevation turn the object view; -view sensor has a fixed camera";
    return false;
  }
  return true;
}

/** Parses and checks the command line, the output path included. */
bool
parseOptions(int argc, char** argv, Options& options, std::string& error)
{
  apps::CommandLine line;
  if (!line.parse(argc, argv, optionTable(), {"MESH", "OUT.png"}, error))
    return false;
  options.mesh_path = line.positional()[0];
  options.output_path = line.positional()[1];
  options.edges = line.has("-edges");
  options.color_given = line.has("-color");
  return readView(line, options.sensor_view, error) &&
         readImageSide(line, "-width", options.width, error) &&
         readImageSide(line, "-height", options.height, error) &&
         line.readNumber("-azimuth", options.azimuth, error) &&
         line.readNumber("-elevation", options.elevation, error) &&
         readColor(line, options.color, error) &&
         apps::checkOutputPath(options.output_path, {".png"}, error);
}

/** Swallows VTK's diagnostics (which are multi-line and go to stderr) and remembers the first
 * error or warning, so the tool can report one line of its own. */
class CapturingOutputWindow : public vtkOutputWindow {
public:
  static CapturingOutputWindow*
  New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow)

  void
  DisplayText(const char*) override
  {}
  void
  DisplayErrorText(const char* text) override
  {
    failed_ = true;
    remember(text, first_error_);
  }
  void
  DisplayWarningText(const char* text) override
  {
    remember(text, first_warning_);
  }
  void
  DisplayGenericWarningText(const char* text) override
  {
    remember(text, first_warning_);
  }
  void
  DisplayDebugText(const char*) override
  {}

  /** Whether VTK reported an error since the last clear(). */
  bool
  failed() const
  {
    return failed_;
  }
  /** One line describing the failure: the first specific error, else the first warning. */
  std::string
  problem() const
  {
    if (!first_error_.empty())
      return first_error_;
    return first_warning_.empty() ? std::string("unspecified VTK error") : first_warning_;
  }
  void
  clear()
  {
    failed_ = false;
    first_error_.clear();
    first_warning_.clear();
  }

private:
  CapturingOutputWindow() = default;

  /** Keeps the message itself: VTK prefixes "ERROR: In file, line N" and "Class (0x...): ".
   * The executive's follow-up "Algorithm ... returned failure" says nothing new and is skipped. */
  static void
  remember(const char* text, std::string& slot)
  {
    if (!slot.empty() || text == nullptr)
      return;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos ||
          line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0 ||
          line.rfind("Generic Warning: In ", 0) == 0)
        continue;
      break; // the first line of the message proper
    }
    if (line.find("returned failure for request") != std::string::npos)
      return;
    const std::size_t prefix = line.find("): ");
    if (prefix != std::string::npos)
      line.erase(0, prefix + 3);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.pop_back();
    slot = line.empty() ? std::string("unspecified VTK error") : line;
  }

  std::string first_error_;
  std::string first_warning_;
  bool failed_ = false;
};

vtkStandardNewMacro(CapturingOutputWindow);

/** Loads path with the library's guarded loader (the file is checked before any reader sees
 * it, and every face index after) and hands the mesh, with its vertex colours if it has
 * them, to VTK. */
vtkSmartPointer<vtkPolyData>
loadMesh(const std::string& path, std::string& error)
{
  pcl::PolygonMesh polygon_mesh;
  pcl::sgc::TriangleMesh mesh;
  if (!pcl::sgc::loadPolygonMesh(path, polygon_mesh, error))
    error = "cannot read " + error;
  else if (!pcl::sgc::toTriangleMesh(polygon_mesh, mesh, error))
    error = "cannot read " + path + ": " + error;
  else if (mesh.triangles.empty())
    error = path + " has no faces (a point cloud, or a truncated file)";
  else {
    vtkSmartPointer<vtkPolyData> poly_data = apps::toPolyData(mesh);
    apps::addVertexColors(polygon_mesh.cloud, *poly_data);
    return poly_data;
  }
  return nullptr;
}

/** The camera of a depth sensor: at the origin, looking along +z with y down, its view
 * angle the smallest that shows every vertex in front of it within kFillFraction of the
 * image (at most kMaxSensorViewAngle); false when no vertex lies in front (z > 0). */
bool
frameFromSensor(vtkRenderer& renderer, vtkPolyData& mesh, double aspect)
{
  constexpr double kMaxSensorViewAngle = 150.0;
  vtkPoints& points = *mesh.GetPoints();
  double tan_y = 0.0;
  bool in_front = false;
  for (vtkIdType i = 0; i < points.GetNumberOfPoints(); ++i) {
    double p[3];
    points.GetPoint(i, p);
    if (!(p[2] > 0.0))
      continue;
    in_front = true;
    tan_y = std::max({tan_y,
                      std::abs(p[1]) / p[2] / kFillFraction,
                      std::abs(p[0]) / p[2] / (kFillFraction * aspect)});
  }
  if (!in_front)
    return false;
  const double pi = std::acos(-1.0);
  vtkCamera& camera = *renderer.GetActiveCamera();
  camera.SetPosition(0.0, 0.0, 0.0);
  camera.SetFocalPoint(0.0, 0.0, 1.0);
  camera.SetViewUp(0.0, -1.0, 0.0);
  camera.SetViewAngle(std::clamp(2.0 * std::atan(tan_y) * 180.0 / pi, 1.0, kMaxSensorViewAngle));
  renderer.ResetCameraClippingRange();
  return true;
}

/** Points the camera at \a mesh from the given direction and sets its distance so that the
 * projected object spans kFillFraction of the image in its limiting direction. */
void
frameObject(vtkRenderer& renderer, vtkPolyData& mesh, double azimuth, double elevation, double aspect)
{
  vtkCamera& camera = *renderer.GetActiveCamera();
  renderer.ResetCamera();
  camera.Azimuth(azimuth);
  camera.Elevation(elevation);
  camera.OrthogonalizeViewUp();

  // Camera frame: d points from the object towards the camera, u up, r right.
  std::array<double, 3> focal{}, position{}, up{};
  camera.GetFocalPoint(focal.data());
  camera.GetPosition(position.data());
  camera.GetViewUp(up.data());
  std::array<double, 3> d{position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]};
  const double d_norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(d_norm > 0.0))
    return;
  for (double& c : d)
    c /= d_norm;
  const std::array<double, 3> r{up[1] * d[2] - up[2] * d[1],
                                up[2] * d[0] - up[0] * d[2],
                                up[0] * d[1] - up[1] * d[0]};
  const auto dot = [](const std::array<double, 3>& a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };

  // Lateral extent of the object as seen along d; centre the view on it.
  vtkPoints& points = *mesh.GetPoints();
  const vtkIdType count = points.GetNumberOfPoints();
  double x_min = std::numeric_limits<double>::max(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (vtkIdType i = 0; i < count; ++i) {
    double p[3];
    points.GetPoint(i, p);
    const double x = dot(r, p), y = dot(up, p);
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  const double x_mid = 0.5 * (x_min + x_max), y_mid = 0.5 * (y_min + y_max);
  const double shift_x = x_mid - dot(r, focal.data()), shift_y = y_mid - dot(up, focal.data());
  for (std::size_t k = 0; k < 3; ++k)
    focal[k] += shift_x * r[k] + shift_y * up[k];

  // Smallest distance at which every point lies inside the shrunken view frustum.
  const double pi = std::acos(-1.0);
  const double tan_y = std::tan(0.5 * camera.GetViewAngle() * pi / 180.0) * kFillFraction;
  const double tan_x = tan_y * aspect;
  double distance = 0.0;
  for (vtkIdType i = 0; i < count; ++i) {
    double p[3];
    points.GetPoint(i, p);
    const double rel[3] = {p[0] - focal[0], p[1] - focal[1], p[2] - focal[2]};
    const double depth = dot(d, rel); // towards the camera
    distance = std::max(distance, depth + std::abs(dot(r, rel)) / tan_x);
    distance = std::max(distance, depth + std::abs(dot(up, rel)) / tan_y);
  }
  if (distance > 0.0) {
    camera.SetFocalPoint(focal.data());
    camera.SetPosition(
        focal[0] + distance * d[0], focal[1] + distance * d[1], focal[2] + distance * d[2]);
    camera.SetViewUp(up.data());
  }
  renderer.ResetCameraClippingRange();
}

/** Writes \a window's image to a temporary file next to \a output_path, then renames it. */
bool
writePng(vtkRenderWindow& window,
         const std::string& output_path,
         CapturingOutputWindow& vtk_messages,
         std::string& error)
{
  const std::filesystem::path target(output_path);
  const std::filesystem::path temporary =
      target.parent_path() /
      ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + ".png");

  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(&window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(temporary.string().c_str());
  writer->SetInputConnection(grabber->GetOutputPort());

  vtk_messages.clear();
  try {
    writer->Write();
  }
  catch (const std::bad_alloc&) { // reading back a very large image
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    error = "not enough memory to write " + output_path;
    return false;
  }
  std::error_code status;
  if (vtk_messages.failed() || writer->GetErrorCode() != 0 ||
      !std::filesystem::is_regular_file(temporary, status) ||
      std::filesystem::file_size(temporary, status) == 0) {
    error = "cannot write " + output_path +
            (vtk_messages.failed() ? ": " + vtk_messages.problem() : std::string());
    std::filesystem::remove(temporary, status);
    return false;
  }
  std::filesystem::rename(temporary, target, status);
  if (status) {
    error = "cannot rename " + temporary.string() + " to " + output_path + ": " +
            status.message();
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return false;
  }
  return true;
}

/** Smooth point normals across the whole surface of mesh. */
vtkSmartPointer<vtkPolyDataNormals>
smoothNormals(vtkPolyData* mesh)
{
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(mesh);
  normals->SplittingOff(); // smooth shading across the whole surface
  normals->ConsistencyOn();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  return normals;
}

/** The surface from normals in its vertex colours, or the options' colour when -color is
 * given or the mesh has none (with its edges if asked for), on the background, lit by a
 * light kit. */
vtkSmartPointer<vtkRenderer>
makeScene(vtkPolyDataNormals& normals, bool has_colors, const Options& options)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals.GetOutputPort());
  if (has_colors && !options.color_given) {
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
  }
  else {
    mapper->ScalarVisibilityOff();
  }

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty& property = *actor->GetProperty();
  property.SetColor(options.color[0], options.color[1], options.color[2]);
  property.SetInterpolationToPhong();
  property.SetAmbient(0.12);
  property.SetDiffuse(0.80);
  property.SetSpecular(0.18);
  property.SetSpecularPower(24.0);
  if (options.edges) {
    property.EdgeVisibilityOn();
    property.SetEdgeColor(kEdgeColor[0], kEdgeColor[1], kEdgeColor[2]);
    property.SetLineWidth(1.0);
  }

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  renderer->TwoSidedLightingOn();
  vtkNew<vtkLightKit> lights; // key, fill and back lights that follow the camera
  lights->SetKeyLightIntensity(0.95);
  lights->AddLightsToRenderer(renderer);
  return renderer;
}

/** Computes the normals, frames the object and renders it offscreen at the options' size. */
bool
render(vtkPolyDataNormals& normals,
       vtkRenderer& renderer,
       const Options& options,
       CapturingOutputWindow& vtk_messages,
       vtkRenderWindow& window,
       std::string& error)
{
  normals.Update();
  if (vtk_messages.failed()) {
    error = "cannot compute normals of " + options.mesh_path + ": " + vtk_messages.problem();
    return false;
  }
  const double aspect = static_cast<double>(options.width) / static_cast<double>(options.height);
  if (!options.sensor_view)
    frameObject(renderer, *normals.GetOutput(), options.azimuth, options.elevation, aspect);
  else if (!frameFromSensor(renderer, *normals.GetOutput(), aspect)) {
    error = "-view sensor: no vertex of " + options.mesh_path +
            " lies in front of the sensor (z > 0)";
    return false;
  }
  window.SetOffScreenRendering(1);
  window.SetMultiSamples(8); // anti-aliasing; FXAA reads back black under Xvfb's Mesa
  window.SetSize(options.width, options.height);
  window.AddRenderer(&renderer);
  vtk_messages.clear();
  window.Render();
  if (vtk_messages.failed()) {
    error = "rendering failed: " + vtk_messages.problem();
    return false;
  }
  return true;
}

/** Debian's VTK calls abort() ("bad X server connection") without a display, even
 * offscreen. */
bool
hasDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printHelp))
    return 0;
  const auto fail = [](const std::string& error) {
    print_error("%s: %s\n", kProgram, error.c_str());
    return 1;
  };
  Options options;
  std::string error;
  if (!parseOptions(argc, argv, options, error))
    return fail(error);

  vtkNew<CapturingOutputWindow> vtk_messages;
  vtkOutputWindow::SetInstance(vtk_messages);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK 9 also logs errors itself
  const vtkSmartPointer<vtkPolyData> mesh = loadMesh(options.mesh_path, error);
  if (mesh == nullptr)
    return fail(error);
  if (!hasDisplay()) {
    print_error("%s: no X display; run it under xvfb-run, e.g. xvfb-run -a %s MESH OUT.png\n",
                kProgram,
                kProgram);
    return kExitNoDisplay;
  }

  const vtkSmartPointer<vtkPolyDataNormals> normals = smoothNormals(mesh);
  const bool has_colors = mesh->GetPointData()->GetScalars() != nullptr;
  const vtkSmartPointer<vtkRenderer> renderer = makeScene(*normals, has_colors, options);
  vtkNew<vtkRenderWindow> window;
  bool rendered = false;
  try {
    rendered = render(*normals, *renderer, options, *vtk_messages, *window, error);
  }
  catch (const std::bad_alloc&) { // the window's buffers of a very large image
    error = apps::format(
        "not enough memory to render a %dx%d image", options.width, options.height);
  }
  if (!rendered || !writePng(*window, options.output_path, *vtk_messages, error))
    return fail(error);
  print_info("%s: wrote %s (%dx%d, %lld vertices, %lld faces)\n",
             kProgram,
             options.output_path.c_str(),
             options.width,
             options.height,
             static_cast<long long>(mesh->GetNumberOfPoints()),
             static_cast<long long>(mesh->GetNumberOfPolys()));
  return 0;
}
