#!/usr/bin/env bash
# pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
# SPDX-License-Identifier: BSD-3-Clause
#
# One case of the command-line tool tests (see tools_tests.cmake).
# Usage: run_tool_tests.sh CASE WORKDIR SOURCE_DIR RECONSTRUCT EVALUATE COMPARE RENDER
# WORKDIR is wiped and recreated. Exit 0 = pass, 77 = skipped, anything else = fail.
set -u

if [ $# -ne 7 ]; then
  echo "usage: $0 CASE WORKDIR SOURCE_DIR RECONSTRUCT EVALUATE COMPARE RENDER" >&2
  exit 1
fi
CASE=$1
WORK=$2
SOURCE_DIR=$3
RECONSTRUCT=$4
EVALUATE=$5
COMPARE=$6
RENDER=$7
BUNNY=$SOURCE_DIR/data/bunny.pcd
TOOL_DIR=$(dirname "$RECONSTRUCT") # the other tools are built beside it

fail() {
  echo "FAIL [$CASE]: $*" >&2
  exit 1
}

rm -rf "$WORK" && mkdir -p "$WORK/in" "$WORK/out" || fail "cannot create $WORK"
cd "$WORK" || fail "cannot enter $WORK"

# N points on a Fibonacci lattice of the unit sphere (deterministic, near-uniform), "x y z".
sphere_xyz() {
  awk -v n="$1" 'BEGIN {
    golden = 3.14159265358979 * (3 - sqrt(5));
    for (i = 0; i < n; i++) {
      z = 1 - (2 * i + 1) / n; r = sqrt(1 - z * z); phi = i * golden;
      printf "%.7f %.7f %.7f\n", r * cos(phi), r * sin(phi), z;
    }
  }'
}

# The same sphere as an ASCII PLY point cloud (vertex element only).
sphere_ply() {
  printf 'ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n' "$1"
  printf 'property float z\nend_header\n'
  sphere_xyz "$1"
}

# The same sphere as a PCD with the given SIZE and TYPE for x, y, z, coordinates times SCALE
# (printed as integers for integer types).
sphere_pcd() {
  printf 'VERSION 0.7\nFIELDS x y z\nSIZE %s %s %s\nTYPE %s %s %s\nCOUNT 1 1 1\n' "$2" "$2" "$2" \
    "$3" "$3" "$3"
  printf 'WIDTH %d\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA ascii\n' "$1" "$1"
  sphere_xyz "$1" | awk -v s="$4" -v t="$3" '{
    if (t == "F") printf "%.17g %.17g %.17g\n", $1 * s, $2 * s, $3 * s;
    else printf "%d %d %d\n", int($1 * s + 1000.5) - 1000, int($2 * s + 1000.5) - 1000,
      int($3 * s + 1000.5) - 1000 }'
}

# The same sphere as an ASCII PLY whose x, y, z have the PLY type $2 (coordinates times $3,
# moved by $4 when given, integers for integer types), with extra properties $5 (lines of
# "property TYPE NAME") whose values are the words of $6 on every vertex.
sphere_ply_typed() {
  printf 'ply\nformat ascii 1.0\nelement vertex %d\n' "$1"
  printf 'property %s x\nproperty %s y\nproperty %s z\n%bend_header\n' "$2" "$2" "$2" "${5:-}"
  sphere_xyz "$1" | awk -v s="$3" -v o="${4:-0}" -v t="$2" -v extra="${6:-}" '{
    if (t == "float" || t == "double") printf "%.17g %.17g %.17g", $1 * s + o, $2 * s + o, $3 * s + o;
    else printf "%d %d %d", int($1 * s + o + 0.5), int($2 * s + o + 0.5), int($3 * s + o + 0.5);
    print (extra == "" ? "" : " " extra) }'
}

# A sphere of radius $2 with centre $3 $4 $5, N = $1 points in full double precision.
sphere_at() {
  awk -v n="$1" -v r="$2" -v cx="$3" -v cy="$4" -v cz="$5" 'BEGIN {
    golden = 3.14159265358979 * (3 - sqrt(5));
    for (i = 0; i < n; i++) {
      z = 1 - (2 * i + 1) / n; rr = sqrt(1 - z * z); phi = i * golden;
      printf "%.17g %.17g %.17g\n", cx + r * rr * cos(phi), cy + r * rr * sin(phi), cz + r * z;
    }
  }'
}

# Runs the reconstruction and asserts that no field was dropped by PCL's conversion.
expect_no_field_mismatch() {
  expect_success "$RECONSTRUCT" "$@"
  ! grep -q "Failed to find match" stderr.txt || fail "PCL dropped a field: $(cat stderr.txt)"
}

# Runs the command, keeping stdout in stdout.txt and stderr in stderr.txt; sets RC.
run() {
  "$@" > stdout.txt 2> stderr.txt
  RC=$?
}

show_output() {
  echo "--- stdout:" >&2; cat stdout.txt >&2
  echo "--- stderr:" >&2; cat stderr.txt >&2
}

expect_success() {
  run "$@"
  if [ "$RC" -ne 0 ]; then
    show_output
    fail "expected exit 0, got $RC from: $*"
  fi
}

# Asserts a failure: non-zero exit that is not a crash, exactly one message line of the tool
# itself (diagnostics of PCL's readers, "[pcl::...", are not the tool's and are not counted),
# and an empty output directory (no output file, no temporary left behind).
expect_clean_failure() {
  run "$@"
  if [ "$RC" -eq 0 ]; then
    show_output
    fail "expected a non-zero exit, got 0 from: $*"
  fi
  if [ "$RC" -ge 126 ]; then
    show_output
    fail "the tool crashed or could not run (exit $RC) on: $*"
  fi
  local lines
  lines=$(cat stdout.txt stderr.txt | grep -v '^\[pcl::' | grep -c -v '^[[:space:]]*$')
  if [ "$lines" -ne 1 ]; then
    show_output
    fail "expected a one-line message, got $lines lines from: $*"
  fi
  if [ -n "$(ls -A out)" ]; then
    ls -la out >&2
    fail "output directory not empty after a failure of: $*"
  fi
  echo "ok (exit $RC): $(grep -v '^\[pcl::' stderr.txt stdout.txt | head -n 1)"
}

expect_file() {
  [ -s "$1" ] || fail "missing or empty output file $1"
}

# Validates a JSON document on stdin; with a Python expression, also evaluates it on the
# parsed document `d` and fails when it is false.
check_json() {
  python3 -c '
import json, sys
d = json.load(sys.stdin)
expr = sys.argv[1] if len(sys.argv) > 1 else "True"
if not eval("(" + expr + ")"):
    sys.exit("JSON check failed: " + expr)
' "$@"
}

# The mesh loads and evaluates; for the sphere, it is one closed genus-0 component.
evaluate_closed_sphere() {
  expect_success "$EVALUATE" in/sphere.xyz "$1" -json
  check_json 'd["topology"]["components"] == 1 and d["topology"]["boundary_loops"] == 0 and
d["topology"]["per_component"][0]["genus"] == 0' < stdout.txt ||
    fail "the mesh $1 is not a closed genus-0 sphere: $(cat stdout.txt)"
}

# The z component of the area vector (sum of the faces' cross products) of a binary PLY
# mesh with float vertex properties: negative when the mesh faces -z.
area_vector_z() {
  python3 -c '
import struct, sys
data = open(sys.argv[1], "rb").read()
end = data.index(b"end_header\n") + len("end_header\n")
counts, properties, element = {}, 0, None
for words in (line.split() for line in data[:end].decode().splitlines()):
    if words[:1] == ["element"]:
        element = words[1]
        counts[element] = int(words[2])
    elif words[:1] == ["property"] and element == "vertex":
        properties += 1
stride = 4 * properties
vertices = [struct.unpack_from("<3f", data, end + i * stride) for i in range(counts["vertex"])]
offset, z = end + counts["vertex"] * stride, 0.0
for _ in range(counts["face"]):
    n = data[offset]
    a, b, c = (vertices[i] for i in struct.unpack_from("<3i", data, offset + 1))
    offset += 1 + 4 * n
    z += (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
print(z)
' "$1"
}

# A mesh PLY (ASCII) of two triangles on the square [X0,X1] x [Y0,Y1] at depth Z, its
# vertices in colour R G B (0..255): png_stats below finds it in a rendered image.
square_ply() {
  local x0=$1 x1=$2 y0=$3 y1=$4 z=$5 r=$6 g=$7 b=$8
  printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n'
  printf 'property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n'
  printf 'element face 2\nproperty list uchar int vertex_indices\nend_header\n'
  printf '%s %s %s %s %s %s\n' "$x0" "$y0" "$z" "$r" "$g" "$b" "$x1" "$y0" "$z" "$r" "$g" "$b" \
    "$x1" "$y1" "$z" "$r" "$g" "$b" "$x0" "$y1" "$z" "$r" "$g" "$b"
  printf '3 0 1 2\n3 0 2 3\n'
}

# Decodes an 8-bit RGB(A) PNG (as vtkPNGWriter writes them) and prints, as JSON, the image
# size and the pixels that are not the background: count, bounding box, mean colour.
png_stats() {
  python3 - "$1" <<'PY'
import json, struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat = 8, b""
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    pos += 12 + n
    if kind == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
    elif kind == b"IDAT":
        idat += body
ch = {2: 3, 6: 4}[ctype]
raw, stride, prev, i = zlib.decompress(idat), w * ch, bytearray(w * ch), 0
count, box, total = 0, [w, h, -1, -1], [0, 0, 0]
for y in range(h):
    f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
    i += 1 + stride
    for x in range(stride):
        a = line[x - ch] if x >= ch else 0
        b, c = prev[x], (prev[x - ch] if x >= ch else 0)
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    prev = line
    for x in range(w):
        px = line[x * ch:x * ch + 3]
        if max(abs(px[0] - 242), abs(px[1] - 242), abs(px[2] - 245)) > 12:
            count += 1
            box = [min(box[0], x), min(box[1], y), max(box[2], x), max(box[3], y)]
            total = [t + v for t, v in zip(total, px)]
mean = [t / max(count, 1) for t in total]
print(json.dumps({"width": w, "height": h, "count": count, "box": box, "mean": mean}))
PY
}

# Skips the case (exit 77) when xvfb-run is not installed.
require_xvfb() {
  if ! command -v xvfb-run > /dev/null 2>&1; then
    echo "xvfb-run not installed: skipped"
    exit 77
  fi
}

case "$CASE" in
reconstruct_help)
  expect_success "$RECONSTRUCT" -h
  grep -q "Usage" stdout.txt stderr.txt || fail "-h printed no usage"
  ;;
reconstruct_pcd_to_ply)
  [ -f "$BUNNY" ] || fail "missing $BUNNY"
  expect_success "$RECONSTRUCT" "$BUNNY" out/bunny.ply -vertices 2000 -q
  expect_file out/bunny.ply
  expect_success "$EVALUATE" "$BUNNY" out/bunny.ply -json
  check_json 'd["topology"]["components"] >= 1 and d["topology"]["per_component"][0]["faces"] > 3000' \
    < stdout.txt || fail "unexpected bunny mesh: $(cat stdout.txt)"
  ;;
reconstruct_xyz_to_obj)
  sphere_xyz 600 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz out/sphere.obj -vertices 300
  expect_file out/sphere.obj
  grep -q "Saved" stdout.txt || fail "no summary on stdout"
  evaluate_closed_sphere out/sphere.obj
  ;;
reconstruct_ply_to_vtk)
  sphere_xyz 600 > in/sphere.xyz
  sphere_ply 600 > in/sphere.ply
  expect_success "$RECONSTRUCT" in/sphere.ply out/sphere.vtk -vertices 300
  expect_file out/sphere.vtk
  evaluate_closed_sphere out/sphere.vtk
  ;;
reconstruct_xyz_to_stl)
  sphere_xyz 600 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz out/sphere.stl -vertices 300
  expect_file out/sphere.stl
  evaluate_closed_sphere out/sphere.stl
  ;;
reconstruct_max_samples)
  # A cloud of x, y, z only above the budget is read in one pass, keeping the budget's
  # uniform subsample: the same for the same seed.
  [ -f "$BUNNY" ] || fail "missing $BUNNY"
  for run in 1 2; do
    expect_success "$RECONSTRUCT" "$BUNNY" "out/bunny$run.ply" -vertices 800 -max_samples 5000
    grep -q "Sample budget: kept a uniform random subsample of 5000 of the 35947 finite points" \
      stdout.txt || fail "no sample budget line: $(cat stdout.txt)"
    grep -q "input points: 35947, samples: 5000," stdout.txt || fail "summary: $(cat stdout.txt)"
  done
  cmp -s out/bunny1.ply out/bunny2.ply || fail "the same seed gave another mesh"
  expect_success "$RECONSTRUCT" "$BUNNY" out/bunny3.ply -vertices 800 -max_samples 5000 -seed 2
  cmp -s out/bunny1.ply out/bunny3.ply && fail "another seed gave the same mesh"
  # Text files are streamed too; with -sor the filter sees every point and
  # pcl::SmartGrowingCells applies the budget after it.
  sphere_xyz 3000 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz out/sphere.ply -vertices 200 -max_samples 1000
  grep -q "samples: 1000," stdout.txt || fail "xyz: $(cat stdout.txt)"
  expect_success "$RECONSTRUCT" in/sphere.xyz out/sor.ply -vertices 200 -max_samples 1000 -sor 8 3
  grep -q "samples: 1000," stdout.txt || fail "-sor: $(cat stdout.txt)"
  # Under the budget nothing changes.
  expect_success "$RECONSTRUCT" "$BUNNY" out/all.ply -vertices 800 -max_samples 40000
  grep -q "samples: 35947," stdout.txt || fail "under the budget: $(cat stdout.txt)"
  grep -q "Sample budget" stdout.txt && fail "subsampled under the budget"
  rm -f out/*
  expect_clean_failure "$RECONSTRUCT" "$BUNNY" out/bad.ply -max_samples 3
  grep -q "max_samples" stderr.txt || fail "no reason for -max_samples 3: $(cat stderr.txt)"
  expect_clean_failure "$RECONSTRUCT" "$BUNNY" out/bad.ply -max_samples many
  ;;
benchmark_max_samples)
  [ -f "$BUNNY" ] || fail "missing $BUNNY"
  expect_success "$TOOL_DIR/pcl_sgc_benchmark" -points "$BUNNY" -vertices 500 -repeat 1 \
    -max_samples 4000 -save_samples out/kept.pcd
  grep -q "^POINTS 4000$" out/kept.pcd || fail "the benchmark did not keep 4000 samples"
  ;;
make_cloud)
  MAKE=$TOOL_DIR/pcl_sgc_make_cloud
  sphere_ply 500 > in/scan.ply
  printf 'camera 0 0 0 0 0 0 1\nbmesh scan.ply 0 0 0 0 0 0 1\nbmesh scan.ply 3 0 0 0 0 0 1\n' \
    > in/scans.conf
  expect_success "$MAKE" -conf in/scans.conf -points 5000 out/a.pcd
  expect_success "$MAKE" -conf in/scans.conf -points 5000 out/b.pcd -q
  expect_success "$MAKE" -conf in/scans.conf -points 5000 out/c.pcd -seed 2
  cmp -s out/a.pcd out/b.pcd || fail "the same seed gave another cloud"
  cmp -s out/a.pcd out/c.pcd && fail "another seed gave the same cloud"
  grep -a -q "^DATA binary$" out/a.pcd || fail "not a binary PCD"
  grep -a -q "^POINTS 5000$" out/a.pcd || fail "not 5000 points"
  [ -z "$(ls out | grep -v '\.pcd$')" ] || fail "a temporary file was left: $(ls out)"
  expect_success "$RECONSTRUCT" out/a.pcd out/a.ply -vertices 300 -max_samples 2000
  grep -q "input points: 5000, samples: 2000," stdout.txt || fail "reconstruct: $(cat stdout.txt)"
  expect_success "$MAKE" -conf in/scans.conf out/d.pcd -noise 0
  grep -a -q "^POINTS 1000$" out/d.pcd || fail "without -points: not the scans' 1000 points"
  rm -f out/*
  expect_clean_failure "$MAKE" out/e.pcd -points 10
  expect_clean_failure "$MAKE" -conf in/scans.conf out/e.pcd -noise -1
  expect_clean_failure "$MAKE" -conf in/missing.conf out/e.pcd
  expect_clean_failure "$MAKE" -conf in/scans.conf out/e.ply
  # From a mesh: an octahedron, one closed surface.
  printf 'ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n' > in/octahedron.ply
  expect_success "$MAKE" -mesh in/octahedron.ply -points 6000 out/m1.pcd
  expect_success "$MAKE" -mesh in/octahedron.ply -points 6000 out/m2.pcd -q
  cmp -s out/m1.pcd out/m2.pcd || fail "-mesh: the same seed gave another cloud"
  grep -a -q "^POINTS 6000$" out/m1.pcd || fail "-mesh: not 6000 points"
  expect_success "$RECONSTRUCT" out/m1.pcd out/m1.ply -vertices 800
  grep -q "components 1, boundary loops 0, genus 0," stdout.txt ||
    fail "-mesh: the octahedron's cloud is not one closed surface: $(cat stdout.txt)"
  rm -f out/*
  printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n' > in/flat.ply
  expect_clean_failure "$MAKE" -mesh in/flat.ply out/e.pcd
  expect_clean_failure "$MAKE" -mesh in/octahedron.ply -conf in/scans.conf out/e.pcd
  ;;
reconstruct_fail_missing_input)
  expect_clean_failure "$RECONSTRUCT" in/does_not_exist.pcd out/mesh.ply
  ;;
reconstruct_fail_empty_input)
  : > in/empty.pcd
  expect_clean_failure "$RECONSTRUCT" in/empty.pcd out/mesh.ply
  : > in/empty.xyz
  expect_clean_failure "$RECONSTRUCT" in/empty.xyz out/mesh.ply
  ;;
reconstruct_fail_garbage_pcd)
  # Deterministic binary garbage (no PCD header at all).
  awk 'BEGIN { for (i = 0; i < 4000; i++) printf "%c", (i * 7919 + 13) % 251 + 1 }' > in/garbage.pcd
  expect_clean_failure "$RECONSTRUCT" in/garbage.pcd out/mesh.ply
  printf 'this is not a point cloud\n\001\002 garbage\n' > in/text.pcd
  expect_clean_failure "$RECONSTRUCT" in/text.pcd out/mesh.ply
  ;;
reconstruct_fail_garbage_ply)
  printf 'this is not a PLY file\n1 2 3\n' > in/garbage.ply
  expect_clean_failure "$RECONSTRUCT" in/garbage.ply out/mesh.ply
  printf '1 2 3\n4 5 6\nseven eight nine\n' > in/garbage.xyz
  expect_clean_failure "$RECONSTRUCT" in/garbage.xyz out/mesh.ply
  ;;
reconstruct_fail_unknown_input_extension)
  sphere_xyz 100 > in/sphere.abc
  expect_clean_failure "$RECONSTRUCT" in/sphere.abc out/mesh.ply
  ;;
reconstruct_fail_unknown_output_extension)
  sphere_xyz 100 > in/sphere.xyz
  expect_clean_failure "$RECONSTRUCT" in/sphere.xyz out/mesh.xyz
  ;;
reconstruct_fail_unwritable_output_dir)
  sphere_xyz 100 > in/sphere.xyz
  # A directory that does not exist, and a "directory" that is a regular file: both fail for
  # root too (a chmod'ed directory would not).
  expect_clean_failure "$RECONSTRUCT" in/sphere.xyz out/no_such_dir/mesh.ply
  expect_clean_failure "$RECONSTRUCT" in/sphere.xyz in/sphere.xyz/mesh.ply
  ;;
reconstruct_fail_invalid_parameter)
  sphere_xyz 100 > in/sphere.xyz
  expect_clean_failure "$RECONSTRUCT" in/sphere.xyz out/mesh.ply -epsilon_winner 5
  grep -q "epsilon_winner" stderr.txt || fail "the message does not name epsilon_winner"
  ;;
reconstruct_any_coordinate_type)
  # Open3D's default PLY (double), double and integer PCDs, integer PLYs: every type loads.
  sphere_xyz 600 > in/sphere.xyz
  sphere_ply_typed 600 double 1 > in/double.ply
  sphere_pcd 600 8 F 1 > in/double.pcd
  sphere_pcd 600 4 I 1000 > in/int.pcd
  sphere_ply_typed 600 uchar 100 128 > in/uchar.ply
  sphere_ply_typed 600 int 1000 > in/int.ply
  for input in double.ply double.pcd int.pcd uchar.ply int.ply; do
    expect_no_field_mismatch in/$input out/$input.ply -vertices 300
    grep -q "Loaded 600 points (600 finite)" stdout.txt || fail "$input: $(cat stdout.txt)"
    evaluate_closed_sphere out/$input.ply
  done
  ;;
reconstruct_fail_bad_coordinate_fields)
  sphere_xyz 100 | awk 'BEGIN { printf "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 3 1\n";
    printf "WIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA ascii\n" } { print $0, 0 }' > in/count3.pcd
  expect_clean_failure "$RECONSTRUCT" in/count3.pcd out/mesh.ply
  grep -q "field 'x' has COUNT 3" stderr.txt || fail "the message does not name x: $(cat stderr.txt)"
  sphere_pcd 100 4 F 1 | sed 's/^FIELDS x y z/FIELDS x x x/' > in/xxx.pcd
  expect_clean_failure "$RECONSTRUCT" in/xxx.pcd out/mesh.ply
  grep -q "field 'x' appears twice" stderr.txt || fail "the message does not name x: $(cat stderr.txt)"
  ;;
reconstruct_carries_colour_intensity_normals)
  sphere_xyz 600 > in/sphere.xyz
  sphere_ply_typed 600 float 1 0 'property uchar red\nproperty uchar green\nproperty uchar blue\n' \
    '200 100 50' > in/rgb.ply
  expect_no_field_mismatch in/rgb.ply out/rgb.ply -vertices 300
  grep -q "carried to the mesh: rgb" stdout.txt || fail "rgb not carried: $(cat stdout.txt)"
  head -c 600 out/rgb.ply | grep -aq "property uchar red" || fail "no red in out/rgb.ply"
  evaluate_closed_sphere out/rgb.ply
  # Intensity as uchar and as double: converted, not dropped (PCL's mesh writers do not write
  # an intensity field, so only the tool's report can show it).
  for type in uchar double; do
    sphere_ply_typed 600 float 1 0 "property $type intensity\n" '42' > in/i_$type.ply
    expect_no_field_mismatch in/i_$type.ply out/i_$type.ply -vertices 300
    grep -q "carried to the mesh: intensity" stdout.txt || fail "$type intensity: $(cat stdout.txt)"
  done
  # Normals and colour together (PointXYZRGBNormal), with the filters on the same type.
  sphere_xyz 600 | awk '{ print $1, $2, $3, $1, $2, $3, 10, 20, 30 }' |
    { printf 'ply\nformat ascii 1.0\nelement vertex 600\nproperty float x\nproperty float y\n';
      printf 'property float z\nproperty float nx\nproperty float ny\nproperty float nz\n';
      printf 'property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n'; cat; } \
    > in/rgbn.ply
  expect_no_field_mismatch in/rgbn.ply out/rgbn.ply -vertices 300 -sor 8 3 -voxel 0.01
  grep -q "carried to the mesh: rgb, normals" stdout.txt || fail "rgb+normals: $(cat stdout.txt)"
  head -c 600 out/rgbn.ply | grep -aq "property uchar red" || fail "no red in out/rgbn.ply"
  evaluate_closed_sphere out/rgbn.ply
  ;;
reconstruct_text_headers_and_pts)
  sphere_xyz 600 > in/sphere.xyz
  { echo "x y z"; sphere_xyz 600; } > in/header.xyz
  { echo "//X,Y,Z"; sphere_xyz 600 | tr ' ' ','; } > in/header.txt
  { echo 600; sphere_xyz 600 | awk '{ print $0, -100, 10, 200, 30 }'; } > in/scan.pts
  for input in header.xyz header.txt scan.pts; do
    expect_no_field_mismatch in/$input out/$input.ply -vertices 300
    grep -q "Loaded 600 points" stdout.txt || fail "$input: $(cat stdout.txt)"
    cp stdout.txt $input.stdout.txt
    evaluate_closed_sphere out/$input.ply
  done
  grep -q "carried to the mesh: rgb" scan.pts.stdout.txt ||
    fail "pts colour not carried: $(cat scan.pts.stdout.txt)"
  head -c 600 out/scan.pts.ply | grep -aq "property uchar red" || fail "no red in out/scan.pts.ply"
  ;;
reconstruct_range_scans_conf)
  # Two halves of the sphere as two scans: the lower half stored turned by 180 degrees about x
  # (q = 1 0 0 0), the upper half moved by -5 along z (t = 0 0 5).
  sphere_xyz 1200 > in/sphere.xyz
  awk '$3 < 0 { printf "%.7f %.7f %.7f\n", $1, -$2, -$3 }' in/sphere.xyz > in/lower.xyz
  awk '$3 >= 0 { printf "%.7f %.7f %.7f\n", $1, $2, $3 - 5 }' in/sphere.xyz > in/upper.xyz
  printf 'camera 0 0 0 0 0 0 1\nbmesh lower.xyz 0 0 0 1 0 0 0\nbmesh upper.xyz 0 0 5 0 0 0 1\n' \
    > in/scans.conf
  expect_success "$RECONSTRUCT" in/scans.conf out/scans.ply -vertices 400
  grep -q "Loaded 1200 points" stdout.txt || fail "unexpected load: $(cat stdout.txt)"
  evaluate_closed_sphere out/scans.ply
  expect_success "$EVALUATE" in/sphere.xyz out/scans.ply -json
  check_json 'd["distance"]["max_samples_to_mesh"] < 0.05' < stdout.txt ||
    fail "the scans were not merged in place: $(cat stdout.txt)"
  rm -f out/*
  printf 'bmesh missing.xyz 0 0 0 0 0 0 1\n' > in/missing.conf
  expect_clean_failure "$RECONSTRUCT" in/missing.conf out/mesh.ply
  ;;
reconstruct_local_frame_choice)
  # A 10 m sphere at the origin keeps its frame; at UTM-like coordinates it gets the rounded
  # bounding-box centre as offset; -offset none and X,Y,Z override.
  sphere_at 3000 10 0 0 0 > in/origin.xyz
  sphere_at 3000 10 500000 4200000 0 > in/utm.xyz
  expect_success "$RECONSTRUCT" in/origin.xyz out/origin.ply -vertices 500
  ! grep -q "Local frame" stdout.txt || fail "offset at the origin: $(cat stdout.txt)"
  run "$RECONSTRUCT" in/utm.xyz out/utm.ply -vertices 500
  grep -q "Local frame: offset 500000, 4200000, 0;" stdout.txt ||
    fail "no automatic offset at UTM coordinates: $(cat stdout.txt)"
  run "$RECONSTRUCT" in/utm.xyz out/utm.ply -vertices 500 -offset 499990,4200010,1.5
  grep -q "Local frame: offset 499990, 4200010, 1.5;" stdout.txt ||
    fail "-offset X,Y,Z not used: $(cat stdout.txt)"
  expect_success "$RECONSTRUCT" in/utm.xyz out/utm_none.ply -vertices 500 -offset none
  ! grep -q "Local frame" stdout.txt || fail "-offset none used an offset: $(cat stdout.txt)"
  # Coordinates near 1e-44 (float32 denormals) get a power-of-two scale.
  sphere_at 3000 1e-44 0 0 0 > in/tiny.xyz
  run "$RECONSTRUCT" in/tiny.xyz out/tiny.ply -vertices 500
  grep -q "Local frame: offset 0, 0, 0, scale 2^146;" stdout.txt ||
    fail "no scale for coordinates near 1e-44: $(cat stdout.txt)"
  rm -f out/*
  expect_clean_failure "$RECONSTRUCT" in/utm.xyz out/mesh.ply -offset 1,2
  expect_clean_failure "$RECONSTRUCT" in/utm.xyz out/mesh.ply -offset far
  ;;
reconstruct_double_output)
  # Needs pcl::sgc::savePolygonMesh to write FLOAT64 x, y, z (branch meshio): PCL's writers
  # do not; skipped until then. A 10 m sphere at UTM coordinates comes out as precise as at
  # the origin, and so does a unit sphere at 1e7 and one of radius 1e-40.
  sphere_at 3000 10 500000 4200000 0 > in/utm.xyz
  sphere_at 3000 10 0 0 0 > in/origin.xyz
  sphere_at 3000 1 1e7 1e7 0 > in/far.xyz
  sphere_at 3000 1e-40 0 0 0 > in/tiny.xyz
  run "$RECONSTRUCT" in/utm.xyz out/utm.ply -vertices 500
  if [ "$RC" -ne 0 ] && grep -q "cannot save" stderr.txt; then
    echo "the mesh writer cannot write FLOAT64 coordinates yet: skipped"
    exit 77
  fi
  expect_success "$RECONSTRUCT" in/origin.xyz out/origin.ply -vertices 500
  expect_success "$EVALUATE" in/origin.xyz out/origin.ply -json
  origin_rms=$(python3 -c 'import json,sys; print(json.load(sys.stdin)["distance"]["rms_samples_to_mesh"])' < stdout.txt)
  for input in utm far tiny; do
    expect_success "$RECONSTRUCT" in/$input.xyz out/$input.ply -vertices 500
    head -c 400 out/$input.ply | grep -aq "property double x" || fail "$input: no double x"
    expect_success "$EVALUATE" in/$input.xyz out/$input.ply -json
    check_json 'd["quality"]["degenerate_faces"] == 0 and d["quality"]["delaunay_fraction"] > 0.95
and d["topology"]["components"] == 1 and d["topology"]["boundary_loops"] == 0' < stdout.txt ||
      fail "$input: $(cat stdout.txt)"
  done
  expect_success "$EVALUATE" in/utm.xyz out/utm.ply -json
  check_json "d['distance']['rms_samples_to_mesh'] < 2 * $origin_rms" < stdout.txt ||
    fail "UTM sphere less precise than at the origin ($origin_rms): $(cat stdout.txt)"
  ;;
evaluate_happy)
  expect_success "$EVALUATE" -h
  sphere_xyz 600 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz out/sphere.ply -vertices 300 -q
  expect_success "$EVALUATE" in/sphere.xyz out/sphere.ply
  [ -s stdout.txt ] || fail "empty text report"
  expect_success "$EVALUATE" in/sphere.xyz out/sphere.ply -json
  check_json '"topology" in d and "quality" in d and "distance" in d' < stdout.txt ||
    fail "-json output is not the expected JSON object: $(cat stdout.txt)"
  expect_success "$EVALUATE" in/sphere.xyz out/sphere.ply -truth out/sphere.ply -feature_angle 40
  grep -q "^truth: 0 sharp edge(s)" stdout.txt || fail "no feature report: $(cat stdout.txt)"
  ;;
evaluate_sensor)
  # The share of the area seen edge-on, from the sensor -sensor names: by default an
  # organized PCD's VIEWPOINT (z = 4 here, facing the square at z = 2), none for other clouds.
  {
    printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\n'
    printf 'HEIGHT 3\nVIEWPOINT 0 0 4 1 0 0 0\nPOINTS 12\nDATA ascii\n'
    awk 'BEGIN { for (j = 0; j < 3; j++) for (i = 0; i < 4; i++)
      printf "%.6f %.6f 2\n", (i - 1.5) / 3, (j - 1) / 2 }'
  } > in/frame.pcd
  awk 'NR > 11' in/frame.pcd > in/frame.xyz
  printf 'v %s\n' "-.5 -.5 2" ".5 -.5 2" ".5 .5 2" "-.5 .5 2" > in/square.obj
  printf 'f 1 2 3\nf 1 3 4\n' >> in/square.obj
  expect_success "$EVALUATE" in/frame.pcd in/square.obj -json
  check_json 'd["view"]["sensor_origin"] == [0, 0, 4] and d["view"]["edge_on_area_fraction"] == 0
and d["view"]["edge_on_faces"] == 0 and d["quality"]["dihedral_median_degrees"] == 0
and d["topology"]["small_components"] == 0 and d["topology"]["largest_genus"] == 0' < stdout.txt ||
    fail "organized PCD: not seen face-on from its VIEWPOINT: $(cat stdout.txt)"
  expect_success "$EVALUATE" in/frame.pcd in/square.obj
  grep -q "^view from 0,0,4: 0 face(s) seen within 10deg of edge-on" stdout.txt ||
    fail "no view line in the text report: $(cat stdout.txt)"
  expect_success "$EVALUATE" in/frame.pcd in/square.obj -json -sensor 100,0,2.1
  check_json 'd["view"]["sensor_origin"] == [100, 0, 2.1] and d["view"]["edge_on_faces"] == 2
and d["view"]["edge_on_area_fraction"] == 1' < stdout.txt ||
    fail "-sensor X,Y,Z in the square's plane: not edge-on: $(cat stdout.txt)"
  expect_success "$EVALUATE" in/frame.pcd in/square.obj -json -sensor none
  check_json '"view" not in d' < stdout.txt || fail "a view with -sensor none"
  expect_success "$EVALUATE" in/frame.xyz in/square.obj -json
  check_json '"view" not in d' < stdout.txt || fail "a view by default on a text cloud"
  expect_success "$EVALUATE" in/frame.xyz in/square.obj -json -sensor auto
  check_json 'd["view"]["sensor_origin"] == [0, 0, 0]' < stdout.txt ||
    fail "-sensor auto on a text cloud is not the origin: $(cat stdout.txt)"
  for bad in 1,2 1,2,3,4 1,,3 1,2,3, abc 1,2,nan; do
    expect_clean_failure "$EVALUATE" in/frame.pcd in/square.obj -sensor "$bad"
  done
  ;;
evaluate_threads)
  # The report is the same on any number of threads; -threads beyond [0, 1024] is refused.
  sphere_xyz 3000 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz in/sphere.ply -vertices 1000 -q
  expect_success "$EVALUATE" in/sphere.xyz in/sphere.ply -json -threads 1
  cp stdout.txt one.json
  for threads in 2 3 0; do
    expect_success "$EVALUATE" in/sphere.xyz in/sphere.ply -json -threads $threads
    cmp -s stdout.txt one.json || fail "-threads $threads: another report than -threads 1"
  done
  for bad in 1025 -1 abc; do
    expect_clean_failure "$EVALUATE" in/sphere.xyz in/sphere.ply -threads "$bad"
    expect_clean_failure "$COMPARE" in/sphere.xyz -outdir out/compare -threads "$bad"
  done
  ;;
evaluate_fail_missing_mesh)
  sphere_xyz 100 > in/sphere.xyz
  expect_clean_failure "$EVALUATE" in/sphere.xyz out/no_such_mesh.ply
  expect_success "$RECONSTRUCT" in/sphere.xyz in/sphere.ply -vertices 50 -q
  expect_clean_failure "$EVALUATE" in/sphere.xyz in/sphere.ply -truth out/no_such_mesh.ply
  expect_clean_failure "$EVALUATE" in/sphere.xyz in/sphere.ply -truth in/sphere.ply -json
  expect_clean_failure "$EVALUATE" in/sphere.xyz in/sphere.ply -truth in/sphere.ply \
    -feature_angle 180
  ;;
compare_sphere)
  expect_success "$COMPARE" -h
  sphere_xyz 3000 > in/sphere.xyz
  mkdir -p meshes
  expect_success "$COMPARE" in/sphere.xyz -outdir meshes -vertices 500 -json
  check_json 'all(m["ok"] for m in d["methods"]) and [m["method"] for m in d["methods"]] ==
["sgc", "gp3", "poisson"] + ["afront"] * d["afront_available"] and d["points"] == 3000 and
sorted(d["sgc_time_ratios"]) == sorted(m["method"] for m in d["methods"][1:])' < stdout.txt ||
    fail "unexpected comparison: $(cat stdout.txt) $(cat stderr.txt)"
  # The whole process's time holds the method's; the faces' distance to the samples is
  # measured both ways (a face-spread point on the unit sphere's mesh is within a spacing).
  check_json 'all(m["total_seconds"] >= m["load_seconds"] + m["seconds"] > 0 and
0 < m["surface_to_samples"]["rms"] <= m["surface_to_samples"]["max"] < 2 * d["mean_spacing"]
and m["evaluation"]["distance"]["rms_samples_to_mesh"] > 0 for m in d["methods"])' \
    < stdout.txt || fail "times or distances missing or wrong: $(cat stdout.txt)"
  for mesh in sgc gp3 poisson; do expect_file "meshes/$mesh.ply"; done
  # The table form.
  expect_success "$COMPARE" in/sphere.xyz -outdir meshes -vertices 500
  grep -q '^sgc ' stdout.txt && grep -q '^gp3 ' stdout.txt && grep -q '^poisson ' stdout.txt ||
    fail "table misses a method row: $(cat stdout.txt)"
  grep -q '^total time ratios: sgc/gp3 [0-9.]*, sgc/poisson [0-9.]*' stdout.txt ||
    fail "table misses the time ratios: $(cat stdout.txt)"
  # Failures: missing input, an output directory that cannot be created.
  expect_clean_failure "$COMPARE" in/does_not_exist.xyz -outdir out
  expect_clean_failure "$COMPARE" in/sphere.xyz -outdir in/sphere.xyz/meshes
  ;;
compare_double_precision_input)
  # Open3D's PLY (property double) and a PCD with SIZE 8 TYPE F: the same sphere as floats.
  sphere_xyz 1500 > in/sphere.xyz
  {
    printf 'ply\nformat ascii 1.0\nelement vertex 1500\nproperty double x\n'
    printf 'property double y\nproperty double z\nend_header\n'
    cat in/sphere.xyz
  } > in/sphere_double.ply
  {
    printf '# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n'
    printf 'SIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1500\nHEIGHT 1\n'
    printf 'VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1500\nDATA ascii\n'
    cat in/sphere.xyz
  } > in/sphere_double.pcd
  for input in in/sphere_double.ply in/sphere_double.pcd; do
    expect_success "$COMPARE" "$input" -outdir out -vertices 300 -json
    check_json 'd["points"] == 1500 and all(m["ok"] for m in d["methods"]) and
all(m["evaluation"]["topology"]["components"] == 1 and
    m["evaluation"]["topology"]["boundary_loops"] == 0 for m in d["methods"])' < stdout.txt ||
      fail "$input: unexpected comparison: $(cat stdout.txt) $(cat stderr.txt)"
  done
  ;;
compare_outdir_created)
  sphere_xyz 1500 > in/sphere.xyz
  expect_success "$COMPARE" in/sphere.xyz -outdir out/new/meshes -vertices 300
  for mesh in sgc gp3 poisson; do expect_file "out/new/meshes/$mesh.ply"; done
  ;;
compare_method_parameters)
  sphere_xyz 1500 > in/sphere.xyz
  expect_success "$COMPARE" in/sphere.xyz -outdir out -vertices 300 -json -gp3_radius 0.2 \
    -gp3_mu 3 -gp3_max_neighbours 50 -poisson_depth 7 -poisson_samples_per_node 2 \
    -normal_k 12 -orientation tree
  check_json 'all(m["ok"] for m in d["methods"]) and d["methods"][1]["parameters"] ==
{**d["methods"][1]["parameters"], "search_radius": 0.2, "mu": 3, "max_nearest_neighbors": 50,
 "normal_k": 12, "orientation": "tree", "normal_consistency": True,
 "consistent_vertex_ordering": True} and d["methods"][2]["parameters"] ==
{"normal_k": 12, "orientation": "tree", "depth": 7, "samples_per_node": 2}' < stdout.txt ||
    fail "the parameters are not the ones asked for: $(cat stdout.txt)"
  rm -f out/*
  for bad in "-gp3_radius abc" "-gp3_radius 0" "-gp3_radius -1" "-gp3_mu nan" \
             "-gp3_max_neighbours 2" "-poisson_depth 15" "-poisson_depth 1.5" \
             "-poisson_samples_per_node 0" "-normal_k 2" "-orientation centroid" \
             "-gp3_radius"; do
    expect_clean_failure "$COMPARE" in/sphere.xyz -outdir out $bad
    [ "$RC" -eq 1 ] || fail "expected exit 1, got $RC for $bad"
    grep -q -- "${bad%% *}" stderr.txt || fail "the message does not name ${bad%% *}"
  done
  ;;
compare_consistent_normals)
  # A torus, where flipping normals away from the centroid turns the inner half inwards
  # (PCL's Poisson then made genus 18 of it): with normals oriented along a spanning tree,
  # Poisson gives one closed torus and GP3 orders its triangles consistently.
  awk 'BEGIN { pi = 3.14159265358979; nu = 90; nv = 36;
    for (i = 0; i < nu; i++) for (j = 0; j < nv; j++) {
      u = 2 * pi * (i + 0.5 * (j % 2)) / nu; v = 2 * pi * j / nv;
      printf "%.7f %.7f %.7f\n", (1 + 0.4 * cos(v)) * cos(u), (1 + 0.4 * cos(v)) * sin(u),
        0.4 * sin(v);
    } }' > in/torus.xyz
  expect_success "$COMPARE" in/torus.xyz -outdir out -vertices 500 -json
  check_json 'd["methods"][2]["parameters"]["orientation"] == "tree" and
[(t["components"], t["boundary_loops"], t["per_component"][0]["genus"], t["non_manifold_edges"])
 for t in [d["methods"][2]["evaluation"]["topology"]]] == [(1, 0, 1, 0)] and
d["methods"][1]["evaluation"]["topology"]["oriented"]' < stdout.txt ||
    fail "Poisson did not make one closed torus, or GP3 is not oriented: $(cat stdout.txt)"
  # One view (an organized PCD: a depth frame of a wavy wall 2 m away): the normals turn
  # towards the sensor unless the tree is asked for.
  {
    printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 40\n'
    printf 'HEIGHT 30\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1200\nDATA ascii\n'
    awk 'BEGIN { for (j = 0; j < 30; j++) for (i = 0; i < 40; i++) {
      x = (i - 19.5) * 0.025; y = (j - 14.5) * 0.025;
      printf "%.6f %.6f %.6f\n", x, y, 2 + 0.05 * sin(8 * x) * cos(6 * y);
    } }'
  } > in/wall.pcd
  expect_success "$COMPARE" in/wall.pcd -outdir out -vertices 300 -json
  check_json 'd["methods"][1]["parameters"]["orientation"] == "sensor" and
d["methods"][2]["parameters"]["orientation"] == "sensor"' < stdout.txt ||
    fail "an organized cloud did not get normals towards the sensor: $(cat stdout.txt)"
  for mesh in gp3 poisson; do
    python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 0 else 1)" \
      "$(area_vector_z out/$mesh.ply)" || fail "the $mesh mesh does not face the sensor"
  done
  # An organized cloud gets PCL's OrganizedFastMesh as a fourth method: the 40 x 30 grid
  # as one disc of 2 x 39 x 29 triangles.
  check_json 'len(d["methods"]) == 4 + d["afront_available"] and d["methods"][3]["method"] == "ofm" and
d["methods"][3]["ok"] and d["methods"][3]["faces"] == 2262 and
d["methods"][3]["evaluation"]["topology"]["components"] == 1 and
d["methods"][3]["evaluation"]["topology"]["boundary_loops"] == 1' < stdout.txt ||
    fail "no OrganizedFastMesh disc for the organized cloud: $(cat stdout.txt)"
  expect_success "$COMPARE" in/wall.pcd -outdir out -vertices 300 -json -orientation tree
  check_json 'd["methods"][2]["parameters"]["orientation"] == "tree"' < stdout.txt ||
    fail "-orientation tree was not used: $(cat stdout.txt)"
  ;;
compare_advancing_front)
  # CGAL's advancing front ("afront") runs when the tool was built with CGAL; -h and the
  # table say so either way. On the unit sphere's points it makes one closed sphere.
  sphere_xyz 3000 > in/sphere.xyz
  expect_success "$COMPARE" -h
  if ! grep -q "advancing-front reconstruction (afront, CGAL's defaults) runs too" stdout.txt; then
    grep -q "advancing front (afront) is unavailable: built without CGAL" stdout.txt ||
      fail "-h says neither that afront runs nor that it is unavailable: $(cat stdout.txt)"
    expect_success "$COMPARE" in/sphere.xyz -outdir out -vertices 300
    grep -q '^afront   unavailable: built without CGAL' stdout.txt ||
      fail "the table does not say that afront is unavailable: $(cat stdout.txt)"
    echo "built without CGAL: skipped"
    exit 77
  fi
  expect_success "$COMPARE" in/sphere.xyz -outdir out -vertices 300 -json
  check_json '[(m["ok"], m["parameters"], m["vertices"], m["evaluation"]["topology"]["components"],
  m["evaluation"]["topology"]["boundary_loops"], m["evaluation"]["topology"]["non_manifold_edges"],
  m["evaluation"]["topology"]["per_component"][0]["genus"],
  m["evaluation"]["self_intersections"]["face_pairs"])
 for m in d["methods"] if m["method"] == "afront"] ==
[(True, {"radius_ratio_bound": 5, "beta": 0.52}, 3000, 1, 0, 0, 0, 0)] and
d["sgc_time_ratios"]["afront"] > 0' < stdout.txt ||
    fail "afront did not make one closed sphere of the points: $(cat stdout.txt)"
  expect_file out/afront.ply
  ;;
render_xvfb)
  if ! command -v xvfb-run > /dev/null 2>&1; then
    echo "xvfb-run not installed: skipped"
    exit 77
  fi
  sphere_xyz 600 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz in/sphere.ply -vertices 300 -q
  expect_success xvfb-run -a "$RENDER" in/sphere.ply out/sphere.png -width 160 -height 120 -edges
  expect_file out/sphere.png
  [ "$(head -c 8 out/sphere.png | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
    fail "out/sphere.png is not a PNG"
  ;;
render_fail_bad_face_index)
  if ! command -v xvfb-run > /dev/null 2>&1; then
    echo "xvfb-run not installed: skipped"
    exit 77
  fi
  # A face whose vertex index is out of range: the library's loader rejects it before VTK
  # sees the mesh (VTK would read past the points).
  printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n' > in/bad.ply
  printf 'property float z\nelement face 1\nproperty list uchar int vertex_indices\n' >> in/bad.ply
  printf 'end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' >> in/bad.ply
  expect_clean_failure xvfb-run -a "$RENDER" in/bad.ply out/bad.png
  [ "$RC" -eq 1 ] || fail "expected exit 1, got $RC"
  grep -q "out of range" stderr.txt || fail "the message does not name the bad index"
  ;;
render_no_display)
  sphere_xyz 600 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz in/sphere.ply -vertices 300 -q
  run env -u DISPLAY "$RENDER" in/sphere.ply out/sphere.png
  if [ "$RC" -ne 2 ]; then
    show_output
    fail "expected exit 2 without a display, got $RC"
  fi
  grep -q "xvfb-run" stderr.txt || fail "the message does not suggest xvfb-run: $(cat stderr.txt)"
  [ -z "$(ls -A out)" ] || fail "an image was written without a display"
  ;;
version_every_tool)
  for tool in "$RECONSTRUCT" "$EVALUATE" "$COMPARE" "$RENDER" "$TOOL_DIR/pcl_sgc_benchmark" \
    "$TOOL_DIR/pcl_sgc_example_pipeline" "$TOOL_DIR/pcl_sgc_make_cloud"; do
    expect_success "$tool" --version
    grep -q "^$(basename "$tool") (pcl_sgc) [0-9]*\.[0-9]*\.[0-9]*, PCL 1\." stdout.txt ||
      fail "$tool --version printed: $(cat stdout.txt)"
    expect_success "$tool" -h
    for option in -q -v --version; do
      grep -q -- "^  $option " stdout.txt || fail "$tool -h does not list $option"
    done
  done
  ;;
verbose_and_quiet)
  sphere_xyz 600 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz out/v.ply -vertices 100 -v
  rm -f out/v.ply
  expect_clean_failure "$RECONSTRUCT" in/sphere.xyz out/qv.ply -q -v
  grep -q "exclude" stderr.txt || fail "no reason given for -q with -v"
  ;;
reconstruct_fail_voxel_leaf_too_small)
  # PCL's VoxelGrid only warned and passed the cloud through when its voxel indices would
  # overflow; and its own count overflows for leaves this small.
  sphere_xyz 600 > in/sphere.xyz
  for leaf in 1e-4 1e-9 1e-300; do
    expect_clean_failure "$RECONSTRUCT" in/sphere.xyz out/s.ply -voxel "$leaf" -q
    grep -q "too small" stderr.txt || fail "-voxel $leaf: $(cat stderr.txt)"
  done
  expect_success "$RECONSTRUCT" in/sphere.xyz out/s.ply -voxel 0.05 -vertices 100 -q
  ;;
readme_matches_help)
  # Every option a tool's -h lists is in the README, and every tool flag of the README's
  # parameter table is an option of pcl_sgc_reconstruct.
  README=$SOURCE_DIR/README.md
  for tool in "$RECONSTRUCT" "$EVALUATE" "$COMPARE" "$RENDER" "$TOOL_DIR/pcl_sgc_benchmark" \
    "$TOOL_DIR/pcl_sgc_make_cloud"; do
    expect_success "$tool" -h
    for option in $(grep -o '^  -[-a-z0-9_]*' stdout.txt | tr -d ' '); do
      grep -q -E -- "(^|[^a-z0-9_-])$option([^a-z0-9_]|\$)" "$README" ||
        fail "$(basename "$tool") -h lists $option, the README does not"
    done
  done
  table_flags=$(sed -n '/^| parameter | tool flag |/,/^$/p' "$README" | awk -F'|' 'NR > 2 { print $3 }' |
    grep -o -- '-[a-z_]*')
  [ -n "$table_flags" ] || fail "no parameter table with a tool flag column in the README"
  expect_success "$RECONSTRUCT" -h
  for flag in $table_flags; do
    grep -q -- "^  $flag " stdout.txt || fail "pcl_sgc_reconstruct -h does not list $flag"
  done
  ;;
example_pipeline_files)
  # It read PCD only, through PCL's loader, and crashed on junk (exit 139).
  sphere_xyz 2000 > in/sphere.xyz
  expect_success "$TOOL_DIR/pcl_sgc_example_pipeline" in/sphere.xyz out/sphere.obj
  expect_file out/sphere.obj
  rm -f out/sphere.obj
  head -c 3000 /dev/urandom > in/junk.pcd
  cp in/junk.pcd in/junk.ply
  for input in in/junk.pcd in/junk.ply in/missing.pcd; do
    expect_clean_failure "$TOOL_DIR/pcl_sgc_example_pipeline" "$input" out/junk.ply
  done
  expect_clean_failure "$TOOL_DIR/pcl_sgc_example_pipeline" in/sphere.xyz out/sphere.xyz
  ;;
evaluate_fail_nonfinite_mesh)
  sphere_xyz 100 > in/sphere.xyz
  # A NaN vertex (PLY), an infinite one (OBJ), and random bytes named .stl whose triangle
  # count fits the file (random floats: NaN and Inf among them). PCL's kd-tree used to abort.
  printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n' > in/nan.ply
  printf 'property float z\nelement face 2\nproperty list uchar int vertex_indices\n' >> in/nan.ply
  printf 'end_header\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 1 2\n3 0 2 3\n' >> in/nan.ply
  printf 'v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n' > in/inf.obj
  python3 -c '
import random, struct, sys
random.seed(1)
b = bytearray(random.getrandbits(8) for _ in range(84 + 50 * 78))
b[80:84] = struct.pack("<I", 78)
sys.stdout.buffer.write(b)' > in/random.stl
  for mesh in in/nan.ply in/inf.obj in/random.stl; do
    expect_clean_failure "$EVALUATE" in/sphere.xyz "$mesh"
    [ "$RC" -eq 1 ] || fail "expected exit 1 on $mesh, got $RC"
    grep -q "non-finite" stderr.txt || fail "the message does not name the bad vertex: $(cat stderr.txt)"
  done
  ;;
evaluate_fail_declared_size)
  sphere_xyz 100 > in/sphere.xyz
  # Headers that declare far more than the file holds: PCL sizes the vertex buffer by the
  # obj_info grid (300,000,000 points, 3.6 GB), VTK allocates POINTS (1e9, 12 GB). Under a
  # 2 GB address-space limit the allocation would fail; the message must name the header.
  printf 'ply\nformat ascii 1.0\nobj_info num_cols 300000000\nobj_info num_rows 1\n' > in/grid.ply
  printf 'element vertex 3\nproperty float x\nproperty float y\nproperty float z\n' >> in/grid.ply
  printf 'element face 1\nproperty list uchar int vertex_indices\nend_header\n' >> in/grid.ply
  printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >> in/grid.ply
  printf '# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1000000000 float\n' > in/points.vtk
  printf '0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n' >> in/points.vtk
  for mesh in in/grid.ply in/points.vtk; do
    expect_clean_failure bash -c 'ulimit -v 2000000 && exec "$@"' limited "$EVALUATE" in/sphere.xyz "$mesh"
    grep -q "declares" stderr.txt || fail "the message does not name the header: $(cat stderr.txt)"
  done
  ;;
reconstruct_fail_declared_grid)
  # The point loader had the mesh loader's hole: PCL's PLY reader sizes the cloud by the
  # obj_info grid (300,000,000 points, 3.6 GB) before reading a vertex.
  printf 'ply\nformat ascii 1.0\nobj_info num_cols 300000000\nobj_info num_rows 1\n' > in/grid.ply
  printf 'element vertex 3\nproperty float x\nproperty float y\nproperty float z\n' >> in/grid.ply
  printf 'end_header\n0 0 0\n1 0 0\n0 1 0\n' >> in/grid.ply
  expect_clean_failure bash -c 'ulimit -v 2000000 && exec "$@"' limited "$RECONSTRUCT" in/grid.ply \
    out/grid.ply
  grep -q "declares" stderr.txt || fail "the message does not name the header: $(cat stderr.txt)"
  ;;
reconstruct_sheet_faces_the_viewpoint)
  # A depth frame of a wall at z = 2 (organized, so it starts as a sheet): the mesh faces a
  # PCD's VIEWPOINT, at z = 4 here, not the origin (the loader used to drop VIEWPOINT).
  for view in 0 4; do
    {
      printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 40\n'
      printf 'HEIGHT 30\nVIEWPOINT 0 0 %s 1 0 0 0\nPOINTS 1200\nDATA ascii\n' "$view"
      awk 'BEGIN { for (j = 0; j < 30; j++) for (i = 0; i < 40; i++) {
        x = (i - 19.5) * 0.025; y = (j - 14.5) * 0.025;
        printf "%.6f %.6f %.6f\n", x, y, 2 + 0.05 * sin(8 * x) * cos(6 * y);
      } }'
    } > in/wall$view.pcd
    expect_success "$RECONSTRUCT" in/wall$view.pcd out/wall$view.ply -vertices 200 -q
  done
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 0 else 1)" \
    "$(area_vector_z out/wall0.ply)" || fail "the wall does not face the origin"
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) > 0 else 1)" \
    "$(area_vector_z out/wall4.ply)" || fail "the wall does not face its VIEWPOINT at z = 4"
  ;;
reconstruct_summary_clean)
  # The summary counts self-intersecting face pairs and calls a mesh clean only with none
  # and no non-manifold edge.
  sphere_xyz 2000 > in/sphere.xyz
  expect_success "$RECONSTRUCT" in/sphere.xyz out/s.ply -vertices 500
  grep -q "self-intersecting face pairs 0" stdout.txt || fail "no count: $(cat stdout.txt)"
  grep -q "clean yes" stdout.txt || fail "a clean sphere not called clean: $(cat stdout.txt)"
  ;;
reconstruct_disk_full)
  sphere_xyz 600 > in/sphere.xyz
  # A file-size limit of 8 KiB (SIGXFSZ ignored: write() fails with EFBIG, as on a full
  # disk) while a mesh of about 15 KiB is saved over a good one: the tool must fail and the
  # good mesh stay as it was, with no temporary file left.
  for ext in ply obj vtk stl; do
    expect_success "$RECONSTRUCT" in/sphere.xyz out/mesh.$ext -vertices 300 -q
    cp out/mesh.$ext good.$ext
    run bash -c 'trap "" XFSZ; ulimit -f 8 && exec "$@"' limited "$RECONSTRUCT" in/sphere.xyz \
      out/mesh.$ext -vertices 300 -seed 2 -q
    [ "$RC" -eq 1 ] || { show_output; fail "expected exit 1 on a full disk ($ext), got $RC"; }
    grep -q "^Error: " stderr.txt || { show_output; fail "no error message ($ext)"; }
    cmp -s good.$ext out/mesh.$ext || fail "the existing mesh.$ext was changed"
    [ "$(ls -A out | wc -l)" -eq 1 ] || { ls -la out >&2; fail "a temporary file was left ($ext)"; }
    rm out/mesh.$ext
  done
  ;;
render_fail_bad_face_index_formats)
  require_xvfb
  # Face indices out of range in each mesh format (the old tool segfaulted in VTK).
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > in/bad.obj
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 100000000000000000000\n' > in/huge.obj
  printf '# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n' > in/bad.vtk
  printf '0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 7\n' >> in/bad.vtk
  printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n' > in/neg.ply
  printf 'property float z\nelement face 1\nproperty list uchar int vertex_indices\n' >> in/neg.ply
  printf 'end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n' >> in/neg.ply
  for mesh in in/bad.obj in/huge.obj in/bad.vtk in/neg.ply; do
    expect_clean_failure xvfb-run -a "$RENDER" "$mesh" out/bad.png
    [ "$RC" -eq 1 ] || fail "expected exit 1 on $mesh, got $RC"
  done
  ;;
render_vertex_colors)
  require_xvfb
  # A red square in front of the default camera: drawn red, or blue with -color.
  square_ply -1 1 -1 1 0 230 20 20 > in/red.ply
  expect_success xvfb-run -a "$RENDER" in/red.ply out/red.png -width 160 -height 120
  png_stats out/red.png > stats.json
  check_json 'd["count"] > 1000 and d["mean"][0] > d["mean"][1] + 60 and d["mean"][0] > d["mean"][2] + 60' \
    < stats.json || fail "the vertex colours are not shown: $(cat stats.json)"
  expect_success xvfb-run -a "$RENDER" in/red.ply out/blue.png -width 160 -height 120 -color 0,0,1
  png_stats out/blue.png > stats.json
  check_json 'd["count"] > 1000 and d["mean"][2] > d["mean"][0] + 60' < stats.json ||
    fail "-color does not override the vertex colours: $(cat stats.json)"
  ;;
render_sensor_view)
  require_xvfb
  expect_success "$RENDER" -h
  grep -q -- "-view" stdout.txt stderr.txt || fail "-h does not list -view"
  # A square at depth 2 with x and y positive: seen from the sensor (x right, y down) it lies
  # in the lower right quarter of the image, and the view angle frames it (the farther
  # corner at 80 % of the half image from the centre: row 108 of 120).
  square_ply 0.2 1 0.3 1 2 40 160 40 > in/square.ply
  expect_success xvfb-run -a "$RENDER" in/square.ply out/sensor.png -width 160 -height 120 -view sensor
  png_stats out/sensor.png > stats.json
  check_json 'd["count"] > 500 and d["box"][0] >= 80 and d["box"][1] >= 60 and
d["box"][3] >= 104' < stats.json ||
    fail "the sensor view does not show the square in the lower right: $(cat stats.json)"
  rm out/sensor.png
  expect_clean_failure "$RENDER" in/square.ply out/x.png -view top
  expect_clean_failure "$RENDER" in/square.ply out/x.png -view sensor -azimuth 10
  square_ply 0 1 0 1 -2 40 160 40 > in/behind.ply
  expect_clean_failure xvfb-run -a "$RENDER" in/behind.ply out/x.png -view sensor
  ;;
render_fail_huge_image)
  require_xvfb
  # The largest image allowed (16384 x 16384, 805 MB of RGB) with a 3 GB address space:
  # VTK's std::bad_alloc used to end the tool uncaught (exit 134).
  square_ply -1 1 -1 1 0 230 20 20 > in/red.ply
  expect_clean_failure xvfb-run -a bash -c 'ulimit -v 3000000 && exec "$@"' limited "$RENDER" \
    in/red.ply out/huge.png -width 16384 -height 16384
  [ "$RC" -eq 1 ] || fail "expected exit 1, got $RC"
  grep -q "memory" stderr.txt || fail "the message does not say memory: $(cat stderr.txt)"
  ;;
*)
  fail "unknown case"
  ;;
esac
echo "PASS [$CASE]"
exit 0
