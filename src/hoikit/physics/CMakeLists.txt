# Inertial properties of rigid bodies (seed 004 §2.1): exact mass properties of
# triangle meshes and primitives, composite bodies with cavities, the modular test
# object of seed 004 §4.2, and the grasp statics that relate fingertip forces to the
# mass and centre of mass (§4.3).
hoikit_library(physics LAYER 2
  SOURCES mass_properties.cc primitives.cc mesh_topology.cc mesh_mass.cc materials.cc
          modular_object.cc grasp_statics.cc equilibrium_check.cc com_from_forces.cc
  DEPS geometry
  EXTERNAL Eigen3::Eigen)

hoikit_test(physics
  SOURCES mass_properties_test.cc mesh_mass_test.cc modular_object_test.cc
          com_from_forces_test.cc equilibrium_check_test.cc
  DEPS physics testing)
