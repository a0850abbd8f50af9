hoikit_library(geometry LAYER 1
  SOURCES rigid3.cc rotation.cc procrustes.cc triangulation.cc triangle_mesh.cc
          look_at.cc ceres_logging.cc mesh_surface.cc star_mesh.cc
  DEPS core
  EXTERNAL Eigen3::Eigen Ceres::ceres nanoflann::nanoflann)

hoikit_test(geometry
  SOURCES rigid3_test.cc rotation_test.cc rotation_autodiff_test.cc procrustes_test.cc
          triangulation_test.cc look_at_test.cc ceres_logging_test.cc mesh_surface_test.cc
  DEPS geometry testing)
