strand_add_test(test_core
  SOURCES test_params.cpp test_scenario_errors.cpp test_plugin_loading.cpp test_dof_map.cpp test_assembly.cpp
          test_element_refusal.cpp
  LIBRARIES strand_spring_mass)
strand_add_test(test_linear_solvers SOURCES test_linear_solvers.cpp LIBRARIES SuiteSparse::SuiteSparse)
strand_add_test(test_solver_state SOURCES test_solver_state.cpp LIBRARIES SuiteSparse::SuiteSparse)
