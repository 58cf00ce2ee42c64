# CTest tests of the command-line tools (label "tools"), included from test/CMakeLists.txt
# when the tools are built. Every test is one case of run_tool_tests.sh, run in its own
# scratch directory under the build tree; the inputs are generated there by the script
# (a Fibonacci-lattice sphere, written as .xyz, ASCII .ply and .pcd) except the Stanford
# bunny, data/bunny.pcd, for one happy path.
find_program(PCL_SGC_BASH bash REQUIRED)

set(_pcl_sgc_tool_cases
  reconstruct_help
  reconstruct_pcd_to_ply
  reconstruct_xyz_to_obj
  reconstruct_ply_to_vtk
  reconstruct_xyz_to_stl
  reconstruct_max_samples
  benchmark_max_samples
  make_cloud
  reconstruct_fail_missing_input
  reconstruct_fail_empty_input
  reconstruct_fail_garbage_pcd
  reconstruct_fail_garbage_ply
  reconstruct_fail_unknown_input_extension
  reconstruct_fail_unknown_output_extension
  reconstruct_fail_unwritable_output_dir
  reconstruct_fail_invalid_parameter
  reconstruct_any_coordinate_type
  reconstruct_fail_bad_coordinate_fields
  reconstruct_carries_colour_intensity_normals
  reconstruct_text_headers_and_pts
  reconstruct_range_scans_conf
  reconstruct_local_frame_choice
  reconstruct_double_output
  evaluate_happy
  evaluate_fail_missing_mesh
  evaluate_threads
  evaluate_sensor
  compare_sphere
  compare_double_precision_input
  compare_outdir_created
  compare_method_parameters
  compare_consistent_normals
  compare_advancing_front
  render_xvfb
  render_fail_bad_face_index
  render_no_display
  version_every_tool
  verbose_and_quiet
  example_pipeline_files
  reconstruct_fail_voxel_leaf_too_small
  readme_matches_help
  reconstruct_fail_declared_grid
  reconstruct_summary_clean
  reconstruct_sheet_faces_the_viewpoint
  evaluate_fail_nonfinite_mesh
  evaluate_fail_declared_size
  reconstruct_disk_full
  render_fail_bad_face_index_formats
  render_vertex_colors
  render_sensor_view
  render_fail_huge_image
)

foreach(_case IN LISTS _pcl_sgc_tool_cases)
  add_test(NAME tools_${_case}
    COMMAND ${PCL_SGC_BASH} ${CMAKE_CURRENT_LIST_DIR}/run_tool_tests.sh ${_case}
      ${CMAKE_CURRENT_BINARY_DIR}/tools_scratch/${_case}
      ${PROJECT_SOURCE_DIR}
      $<TARGET_FILE:pcl_sgc_reconstruct>
      $<TARGET_FILE:pcl_sgc_evaluate>
      $<TARGET_FILE:pcl_sgc_compare>
      $<TARGET_FILE:pcl_sgc_render>)
  set_tests_properties(tools_${_case} PROPERTIES LABELS tools TIMEOUT 60)
endforeach()
# 77: built without CGAL.
set_tests_properties(tools_compare_advancing_front PROPERTIES SKIP_RETURN_CODE 77)
# 77: xvfb-run is not installed.
set_tests_properties(tools_render_xvfb tools_render_fail_bad_face_index
  tools_render_fail_bad_face_index_formats tools_render_vertex_colors
  tools_render_sensor_view tools_render_fail_huge_image PROPERTIES SKIP_RETURN_CODE 77)
