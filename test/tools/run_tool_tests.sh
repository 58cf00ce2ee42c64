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
["sgc", "gp3", "poisson"] and d["points"] == 3000' < stdout.txt ||
    fail "unexpected comparison: $(cat stdout.txt) $(cat stderr.txt)"
  for mesh in sgc gp3 poisson; do expect_file "meshes/$mesh.ply"; done
  # The table form.
  expect_success "$COMPARE" in/sphere.xyz -outdir meshes -vertices 500
  grep -q '^sgc ' stdout.txt && grep -q '^gp3 ' stdout.txt && grep -q '^poisson ' stdout.txt ||
    fail "table misses a method row: $(cat stdout.txt)"
  # Failures: missing input, missing output directory.
  expect_clean_failure "$COMPARE" in/does_not_exist.xyz -outdir out
  expect_clean_failure "$COMPARE" in/sphere.xyz -outdir out/no_such_dir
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
