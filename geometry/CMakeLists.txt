find_package(assimp 5.2 REQUIRED)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(PROJ REQUIRED CONFIG)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)

add_library(hp_geometry
  src/atomic_file.cpp
  src/cell_mask.cpp
  src/text_format.cpp
  src/cityjson.cpp
  src/ground_model.cpp
  src/mesh_classes.cpp
  src/diagnostics.cpp
  src/georef.cpp
  src/grid_abstraction.cpp
  src/city_generator.cpp
  src/grid_world.cpp
  src/grid_generator.cpp
  src/grid_route_check.cpp
  src/layer_raster.cpp
  src/memory_budget.cpp
  src/parallel.cpp
  src/map_projection.cpp
  src/mesh_import.cpp
  src/mosaic.cpp
  src/octree_collision.cpp
  src/scene_tiles.cpp
  src/tile_grid.cpp
  src/triangle_mesh.cpp
  src/voxel_cache.cpp
  src/voxel_columns.cpp
  src/voxelizer.cpp
  src/zip_archive.cpp
)
target_include_directories(hp_geometry PUBLIC include)
target_include_directories(hp_geometry PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(hp_geometry PUBLIC ${OCTOMAP_LIBRARIES} hp_exact PRIVATE assimp::assimp fcl nlohmann_json::nlohmann_json PkgConfig::MINIZIP ${GeographicLib_LIBRARIES} PROJ::proj)
target_include_directories(hp_geometry PRIVATE ${GeographicLib_INCLUDE_DIRS})

# CGAL in a target of its own: it costs ~30 s per file to compile and adds -frounding-math.
add_library(hp_exact exact/mesh_distance.cpp exact/polygon_triangulation.cpp)
target_include_directories(hp_exact PUBLIC include)
target_link_libraries(hp_exact PRIVATE CGAL::CGAL)
