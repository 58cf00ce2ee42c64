/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_render.cpp
 * Renders a triangle mesh (.ply, .vtk, .obj or .stl) offscreen to a PNG image with smooth
 * shading, an optional wireframe overlay and a camera that frames the whole object. Meant for
 * quick visual checks of reconstructions, e.g. in reports or continuous integration.
 *
 * Debian's VTK needs an X server even for offscreen rendering, so without a display the tool
 * stops with exit code 2 and suggests xvfb-run instead of letting VTK abort the process.
 *
 * Exit codes: 0 success, 1 bad command line / unreadable input / unwritable output,
 * 2 no X display. */

#include <pcl/console/parse.h>
#include <pcl/console/print.h>

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkLightKit.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataReader.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace {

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

void
printHelp(const char* program)
{
  print_info("Render a triangle mesh offscreen to a PNG image.\n"
             "Usage: %s MESH OUT.png [options]\n"
             "  MESH              triangle mesh: .ply, .vtk, .obj or .stl\n"
             "  OUT.png           image to write (written to a temporary file, then renamed)\n"
             "  -width W          image width in pixels (default 800)\n"
             "  -height H         image height in pixels (default 600)\n"
             "  -edges            draw the triangle edges as thin dark lines\n"
             "  -azimuth DEG      camera rotation about the view-up axis (default 30)\n"
             "  -elevation DEG    camera rotation up over the object (default 20)\n"
             "  -color r,g,b      surface colour, components in [0,1] or 0..255\n"
             "                    (default %.2f,%.2f,%.2f, light clay)\n"
             "  -h                print this help and exit\n"
             "Needs an X display (Debian's VTK opens one even offscreen); without one use\n"
             "  xvfb-run -a %s MESH OUT.png\n",
             program,
             kDefaultColor[0],
             kDefaultColor[1],
             kDefaultColor[2],
             program);
}

/** Number of values each option takes. */
const std::map<std::string, int>&
optionArity()
{
  static const std::map<std::string, int> arity{{"-width", 1},
                                                {"-height", 1},
                                                {"-edges", 0},
                                                {"-azimuth", 1},
                                                {"-elevation", 1},
                                                {"-color", 1},
                                                {"-h", 0},
                                                {"--help", 0}};
  return arity;
}

/** Splits the command line into positional arguments, rejecting unknown options and options
 * that miss their value. The values themselves are parsed with pcl::console afterwards. */
bool
checkCommandLine(int argc, char** argv, std::vector<std::string>& positional, std::string& error)
{
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument.size() < 2 || argument[0] != '-') {
      positional.push_back(argument);
      continue;
    }
    const auto it = optionArity().find(argument);
    if (it == optionArity().end()) {
      error = "unknown option " + argument + " (see -h)";
      return false;
    }
    if (i + it->second >= argc) {
      error = "option " + argument + " needs a value";
      return false;
    }
    i += it->second;
  }
  return true;
}

/** The raw text following \a option on the command line, or nullptr if it is absent. */
const char*
rawValue(int argc, char** argv, const char* option)
{
  const int index = pcl::console::find_argument(argc, argv, option);
  return (index >= 0 && index + 1 < argc) ? argv[index + 1] : nullptr;
}

/** Strict decimal parse of the whole of \a text. */
bool
parseDouble(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

/** Reads an option holding a finite number, keeping \a value when the option is absent. */
bool
readNumber(int argc, char** argv, const char* option, double& value, std::string& error)
{
  const char* raw = rawValue(argc, argv, option);
  if (raw == nullptr)
    return true;
  double parsed = 0.0;
  // pcl::console is lenient (atof-like); reject trailing garbage ourselves.
  if (!parseDouble(raw, parsed) || pcl::console::parse_argument(argc, argv, option, parsed) < 0) {
    error = std::string("option ") + option + " expects a number, got '" + raw + "'";
    return false;
  }
  value = parsed;
  return true;
}

bool
readImageSide(int argc, char** argv, const char* option, int& value, std::string& error)
{
  double side = value;
  if (!readNumber(argc, argv, option, side, error))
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
readColor(int argc, char** argv, std::array<double, 3>& color, std::string& error)
{
  std::string text;
  if (pcl::console::parse_argument(argc, argv, "-color", text) < 0)
    return true;
  std::array<double, 3> parsed{};
  std::size_t start = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t comma = text.find(',', start);
    const bool last = (k == 2);
    if (last != (comma == std::string::npos) ||
        !parseDouble(text.substr(start, last ? std::string::npos : comma - start), parsed[k]) ||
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

std::string
lowerCaseExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return extension;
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

/** One property of a PLY element: a scalar, or a list with a count type and an item type. */
struct PlyProperty {
  std::string name;
  int size = 0;       // bytes of the scalar or list item
  int count_size = 0; // bytes of the list count; 0 for scalars
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

/** Size in bytes of a PLY scalar type, 0 if unknown. */
int
plyTypeSize(const std::string& type)
{
  static const std::map<std::string, int> sizes{
      {"char", 1},   {"uchar", 1},   {"int8", 1},   {"uint8", 1},   {"short", 2},
      {"ushort", 2}, {"int16", 2},   {"uint16", 2}, {"int", 4},     {"uint", 4},
      {"int32", 4},  {"uint32", 4},  {"float", 4},  {"float32", 4}, {"double", 8},
      {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

/** Reads an unsigned list count of \a size bytes stored with the given endianness. */
bool
readBinaryCount(std::istream& in, int size, bool big_endian, std::uint64_t& count)
{
  unsigned char bytes[4] = {0, 0, 0, 0};
  if (!in.read(reinterpret_cast<char*>(bytes), size))
    return false;
  count = 0;
  for (int k = 0; k < size; ++k)
    count |= static_cast<std::uint64_t>(bytes[big_endian ? size - 1 - k : k]) << (8 * k);
  return true;
}

/** Steps over every element instance of a PLY body; fails if the data ends early. */
bool
checkPlyBody(std::istream& in,
             const std::vector<PlyElement>& elements,
             bool ascii,
             bool big_endian,
             std::string& error)
{
  error = "truncated (the data ends before the counts in the header are reached)";
  std::string token;
  for (const PlyElement& element : elements) {
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        std::uint64_t items = 1;
        if (ascii) {
          if (property.count_size != 0) {
            if (!(in >> token))
              return false;
            char* end = nullptr;
            items = std::strtoull(token.c_str(), &end, 10);
            if (token[0] == '-' || *end != '\0') {
              error = "bad list length '" + token + "' in element " + element.name;
              return false;
            }
          }
          for (std::uint64_t k = 0; k < items; ++k)
            if (!(in >> token))
              return false;
        }
        else {
          if (property.count_size != 0 &&
              !readBinaryCount(in, property.count_size, big_endian, items))
            return false;
          const auto bytes = static_cast<std::streamsize>(items * property.size);
          if (!in.ignore(bytes) || in.gcount() != bytes)
            return false;
        }
      }
    }
  }
  error.clear();
  return true;
}

/** Walks the structure of a PLY file without interpreting values. VTK's PLY code prints a line
 * per missing element and then crashes on truncated files or on a vertex element without
 * x, y and z, so such files are rejected here first. */
bool
checkPlyStructure(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply") {
    error = "not a PLY file (no 'ply' magic)";
    return false;
  }
  std::string format;
  std::vector<PlyElement> elements;
  bool header_done = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      header_done = true;
      break;
    }
    if (keyword == "format") {
      words >> format;
    }
    else if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count)) {
        error = "malformed header line '" + line + "'";
        return false;
      }
      elements.push_back(element);
    }
    else if (keyword == "property") {
      std::string type;
      PlyProperty property;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        property.count_size = plyTypeSize(count_type);
        property.size = plyTypeSize(item_type);
        if (property.count_size > 4)
          property.count_size = 0;
      }
      else {
        property.size = plyTypeSize(type);
      }
      if (!(words >> property.name) || property.size == 0 ||
          (type == "list" && property.count_size == 0) || elements.empty()) {
        error = "malformed header line '" + line + "'";
        return false;
      }
      elements.back().properties.push_back(property);
    }
    else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      error = "malformed header line '" + line + "'";
      return false;
    }
  }
  if (!header_done) {
    error = "the header has no end_header";
    return false;
  }
  const bool ascii = (format == "ascii");
  const bool big_endian = (format == "binary_big_endian");
  if (!ascii && !big_endian && format != "binary_little_endian") {
    error = "unknown PLY format '" + format + "'";
    return false;
  }

  bool has_vertices = false;
  for (const PlyElement& element : elements) {
    if (element.name != "vertex")
      continue;
    int coordinates = 0;
    for (const PlyProperty& property : element.properties)
      if (property.count_size == 0 &&
          (property.name == "x" || property.name == "y" || property.name == "z"))
        ++coordinates;
    has_vertices = (coordinates == 3);
  }
  if (!has_vertices) {
    error = "no vertex element with x, y and z";
    return false;
  }

  return checkPlyBody(in, elements, ascii, big_endian, error);
}

/** vtkSTLReader quietly returns the triangles before the end of a truncated binary STL; reject
 * a binary file shorter than the triangle count in its header says. ASCII files (starting with
 * "solid") and files too short for a header are left to vtkSTLReader, which reports those. */
bool
checkStlSize(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, sizeof(header));
  if (in.gcount() < static_cast<std::streamsize>(sizeof(header)) ||
      std::string(header, 5) == "solid")
    return true;
  std::uint64_t triangles = 0;
  for (int k = 0; k < 4; ++k)
    triangles |= static_cast<std::uint64_t>(static_cast<unsigned char>(header[80 + k])) << (8 * k);
  std::error_code status;
  const std::uintmax_t size = std::filesystem::file_size(path, status);
  if (!status && size < 84 + 50 * triangles) {
    error = "truncated binary STL (the header announces " + std::to_string(triangles) +
            " triangles, the file holds " + std::to_string((size - 84) / 50) + ")";
    return false;
  }
  return true;
}

/** Reads \a path with the VTK reader matching its extension. */
vtkSmartPointer<vtkPolyData>
readMesh(const std::string& path, CapturingOutputWindow& vtk_messages, std::string& error)
{
  const std::string extension = lowerCaseExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".ply") {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(path.c_str());
    reader = ply;
  }
  else if (extension == ".vtk") {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(path.c_str());
    reader = legacy;
  }
  else if (extension == ".obj") {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(path.c_str());
    reader = obj;
  }
  else if (extension == ".stl") {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(path.c_str());
    reader = stl;
  }
  else {
    error = "unsupported mesh format '" + extension + "' of " + path +
            " (expected .ply, .vtk, .obj or .stl)";
    return nullptr;
  }

  std::error_code status;
  if (!std::filesystem::is_regular_file(path, status) || !std::ifstream(path).good()) {
    error = "cannot open " + path;
    return nullptr;
  }

  if ((extension == ".ply" && !checkPlyStructure(path, error)) ||
      (extension == ".stl" && !checkStlSize(path, error))) {
    error = "cannot read " + path + ": " + error;
    return nullptr;
  }

  vtk_messages.clear();
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (vtk_messages.failed() || reader->GetErrorCode() != 0) {
    error = "cannot read " + path + ": " + vtk_messages.problem();
    return nullptr;
  }
  if (mesh == nullptr || mesh->GetNumberOfPoints() == 0) {
    error = "cannot read " + path + ": no vertices (empty or corrupt file)";
    return nullptr;
  }
  if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0) {
    error = path + " has no faces (a point cloud, or a truncated file)";
    return nullptr;
  }
  return mesh;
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
  writer->Write();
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

} // namespace

int
main(int argc, char** argv)
{
  if (pcl::console::find_switch(argc, argv, "-h") ||
      pcl::console::find_switch(argc, argv, "--help")) {
    printHelp(argv[0]);
    return 0;
  }

  std::string error;
  std::vector<std::string> positional;
  if (!checkCommandLine(argc, argv, positional, error)) {
    print_error("%s: %s\n", kProgram, error.c_str());
    return 1;
  }
  if (positional.size() != 2) {
    print_error("%s: expected exactly two arguments, MESH and OUT.png (see -h)\n", kProgram);
    return 1;
  }
  const std::string& mesh_path = positional[0];
  const std::string& output_path = positional[1];

  int width = 800, height = 600;
  double azimuth = 30.0, elevation = 20.0;
  std::array<double, 3> color = kDefaultColor;
  if (!readImageSide(argc, argv, "-width", width, error) ||
      !readImageSide(argc, argv, "-height", height, error) ||
      !readNumber(argc, argv, "-azimuth", azimuth, error) ||
      !readNumber(argc, argv, "-elevation", elevation, error) ||
      !readColor(argc, argv, color, error)) {
    print_error("%s: %s\n", kProgram, error.c_str());
    return 1;
  }
  const bool edges = pcl::console::find_switch(argc, argv, "-edges");

  if (lowerCaseExtension(output_path) != ".png") {
    print_error("%s: output %s must end in .png\n", kProgram, output_path.c_str());
    return 1;
  }
  {
    std::error_code status;
    const std::filesystem::path directory =
        std::filesystem::absolute(output_path, status).parent_path();
    if (status || !std::filesystem::is_directory(directory, status)) {
      print_error("%s: output directory of %s does not exist\n", kProgram, output_path.c_str());
      return 1;
    }
  }

  vtkNew<CapturingOutputWindow> vtk_messages;
  vtkOutputWindow::SetInstance(vtk_messages);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK 9 also logs errors itself

  const vtkSmartPointer<vtkPolyData> mesh = readMesh(mesh_path, *vtk_messages, error);
  if (mesh == nullptr) {
    print_error("%s: %s\n", kProgram, error.c_str());
    return 1;
  }

  // Debian's VTK calls abort() ("bad X server connection") without a display, even offscreen.
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || display[0] == '\0') {
    print_error("%s: no X display; run it under xvfb-run, e.g. xvfb-run -a %s MESH OUT.png\n",
                kProgram,
                kProgram);
    return kExitNoDisplay;
  }

  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff(); // smooth shading across the whole surface
  normals->ConsistencyOn();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->ScalarVisibilityOff(); // solid colour even if the file carries vertex colours

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty& property = *actor->GetProperty();
  property.SetColor(color[0], color[1], color[2]);
  property.SetInterpolationToPhong();
  property.SetAmbient(0.12);
  property.SetDiffuse(0.80);
  property.SetSpecular(0.18);
  property.SetSpecularPower(24.0);
  if (edges) {
    property.EdgeVisibilityOn();
    property.SetEdgeColor(kEdgeColor[0], kEdgeColor[1], kEdgeColor[2]);
    property.SetLineWidth(1.0);
  }

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  renderer->TwoSidedLightingOn();
  vtkNew<vtkLightKit> lights; // key, fill and back lights that follow the camera
  lights->SetKeyLightIntensity(0.95);
  lights->AddLightsToRenderer(renderer);

  normals->Update();
  if (vtk_messages->failed()) {
    print_error("%s: cannot compute normals of %s: %s\n",
                kProgram,
                mesh_path.c_str(),
                vtk_messages->problem().c_str());
    return 1;
  }
  frameObject(*renderer,
              *normals->GetOutput(),
              azimuth,
              elevation,
              static_cast<double>(width) / static_cast<double>(height));

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8); // anti-aliasing; FXAA reads back black under Xvfb's Mesa
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  vtk_messages->clear();
  window->Render();
  if (vtk_messages->failed()) {
    print_error("%s: rendering failed: %s\n", kProgram, vtk_messages->problem().c_str());
    return 1;
  }

  if (!writePng(*window, output_path, *vtk_messages, error)) {
    print_error("%s: %s\n", kProgram, error.c_str());
    return 1;
  }
  print_info("%s: wrote %s (%dx%d, %lld vertices, %lld faces)\n",
             kProgram,
             output_path.c_str(),
             width,
             height,
             static_cast<long long>(mesh->GetNumberOfPoints()),
             static_cast<long long>(mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips()));
  return 0;
}
