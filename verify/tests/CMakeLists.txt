# The GoogleTest suites, one folder and one program per layer they test (<layer>/, the program
# <layer>_tests), each linked with what its tests include and nothing more, and the shell tests
# of the natgrad program (cli/), of the installed package (install/) and of the tree.
# CTest runs each GoogleTest case as a test of its own (label `fast`), but a statistical file's
# cases (a stated false-failure rate on a large sample) as one test named after the file
# (labels `fast;statistical`; `nightly;statistical` in a sanitized build), and the calibration
# file's as the test `calibration`. The programs are among the target natgrad_verification's
# (the main job's build, scripts/main.sh).

# CTest starts the costliest tests first when it knows their costs, which a fresh build tree
# takes from test_costs.txt (CTest's own cost file; refresh it with a copy of
# build/Testing/Temporary/CTestCostData.txt after a full run of every label).
set(NATGRAD_COST_FILE "${PROJECT_BINARY_DIR}/Testing/Temporary/CTestCostData.txt")
if(NOT EXISTS "${NATGRAD_COST_FILE}")
  file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/Temporary")
  file(COPY_FILE "${CMAKE_CURRENT_SOURCE_DIR}/test_costs.txt" "${NATGRAD_COST_FILE}")
endif()

# A sanitized build runs its large-sample statistical tests in label `nightly` (every suite's
# sampling loops are exercised at small sizes by the unit tests and properties of `fast`).
set(NATGRAD_LARGE_SAMPLE_LABEL fast)
if(NATGRAD_SANITIZED)
  set(NATGRAD_LARGE_SAMPLE_LABEL nightly)
endif()

# natgrad_test_suites(<variable> <file>): the GoogleTest filter of the suites defined in <file>
# (TEST, TEST_F and TEST_P suites, the last under any instantiation prefix).
function(natgrad_test_suites variable file)
  file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${file}" lines REGEX "^TEST(_F|_P)?\\([A-Za-z0-9_]+,")
  set(filter)
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^TEST(_F|_P)?\\(([A-Za-z0-9_]+),.*" "\\2" suite "${line}")
    list(APPEND filter "${suite}.*" "*/${suite}.*")
  endforeach()
  list(REMOVE_DUPLICATES filter)
  list(JOIN filter ":" filter)
  set(${variable} "${filter}" PARENT_SCOPE)
endfunction()

# natgrad_test_program(<layer> UNITS <unit>… [STATISTICAL <unit>…] [CALIBRATION <unit>]
#                      [LARGE_SAMPLE <Suite.Case>…] LINK <library>…): the program <layer>_tests
# of <layer>/<unit>_test.cc. LARGE_SAMPLE names cases whose samples are large (whole verdicts'
# millions of episodes, convergence to a limit, 10⁶ draws): a sanitized build runs them
# together as the test <layer>_large_sample_cases, label `nightly` (smaller cases of the same
# code stay in `fast`).
function(natgrad_test_program layer)
  cmake_parse_arguments(ARG "" "CALIBRATION" "UNITS;STATISTICAL;LARGE_SAMPLE;LINK" ${ARGN})
  set(program ${layer}_tests)
  set(sources)
  foreach(unit IN LISTS ARG_UNITS ARG_STATISTICAL ARG_CALIBRATION)
    list(APPEND sources ${layer}/${unit}_test.cc)
  endforeach()
  add_executable(${program} ${sources})
  set_property(GLOBAL APPEND PROPERTY NATGRAD_VERIFICATION_PROGRAMS ${program})
  target_link_libraries(${program} PRIVATE ${ARG_LINK} GTest::gtest_main natgrad_warnings)
  target_include_directories(${program} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  set(whole_files)
  foreach(unit IN LISTS ARG_STATISTICAL ARG_CALIBRATION)
    natgrad_test_suites(filter ${layer}/${unit}_test.cc)
    add_test(NAME ${unit} COMMAND ${program} "--gtest_filter=${filter}"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    list(APPEND whole_files "${filter}")
  endforeach()
  if(ARG_STATISTICAL)
    set_tests_properties(${ARG_STATISTICAL} PROPERTIES
                         LABELS "${NATGRAD_LARGE_SAMPLE_LABEL};statistical")
  endif()
  if(ARG_CALIBRATION)
    set_tests_properties(${ARG_CALIBRATION} PROPERTIES LABELS calibration)
  endif()
  if(NATGRAD_SANITIZED AND ARG_LARGE_SAMPLE)
    list(JOIN ARG_LARGE_SAMPLE ":" filter)
    add_test(NAME ${layer}_large_sample_cases COMMAND ${program} "--gtest_filter=${filter}"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(${layer}_large_sample_cases PROPERTIES LABELS nightly)
    list(APPEND whole_files "${filter}")
  endif()
  set(discovered)
  if(whole_files)
    list(JOIN whole_files ":" excluded)
    set(discovered TEST_FILTER "-${excluded}")
  endif()
  gtest_discover_tests(${program} ${discovered} PROPERTIES LABELS fast
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
endfunction()

natgrad_test_program(math
  UNITS matrix_checks regularised_solve fisher_solve sample_intervals sparse_lu sparse_solve
        stein_equation
  LINK natgrad::rollout natgrad::verify SuiteSparse::UMFPACK)
natgrad_test_program(model
  UNITS cart_pole linear_quadratic_system gaussian_linear_policy parameterised_gaussian_policy
        tabular_mdp_policy
  LINK natgrad::verify)
natgrad_test_program(rollout UNITS episode random_stream transition_stream LINK natgrad::rollout)
natgrad_test_program(reference
  UNITS discounted_lq_reference finite_horizon_lq_reference riccati_equation
        average_cost_mdp_reference parameterised_lq_reference discount_near_one advantages
        any_mdp_policy
  STATISTICAL finite_mdp_reference monte_carlo_cost terminal_states
  LINK natgrad::verify)
natgrad_test_program(estimators
  UNITS all_action episodic_nac finite_difference gpomdp_stream lstdq_critic
  STATISTICAL likelihood_ratio mdp_estimators
  LARGE_SAMPLE LstdqCritic.ErrorShrinksLikeOneOverRootN
               EpisodicNac.StartStateBaselineHasTheSameLimit
               EpisodicNac.ConvergesToTheFiniteHorizonNaturalGradientForGammaOne
               GpomdpStream.ConvergesToTheDiscountedTraceGradientNotToTheGradient
  LINK natgrad::learners natgrad::verify)
natgrad_test_program(learners
  UNITS angle_window nac_diagnostics step_rule summary_bytes critic_covariance policy_improvement
  LARGE_SAMPLE CriticCovariance.PredictsTheCriticsMeanSquaredError
               CriticResampler.PredictsTheMedianAngleOfIndependentStreams
  LINK natgrad::learners natgrad::verify)
natgrad_test_program(io UNITS json_writer mdp_file system_file LINK natgrad::io simdjson::simdjson)
natgrad_test_program(dmp
  UNITS dmp_fit movement_primitive reaching_task
  STATISTICAL reaching_estimators
  LINK natgrad::dmp natgrad::verify)
natgrad_test_program(arm UNITS humanoid_arm inverse_kinematics LINK natgrad::arm)
natgrad_test_program(verify
  UNITS richardson_gradient mean_tests sample_size confidence_sequence control_variates verdict
        fisher_verdict consistency repeated_verdicts problem parameterised_problem sampler_check
        episode_controls mdp_policy_problem mdp_sampler_check
  STATISTICAL check_unbiased
  CALIBRATION calibration
  LARGE_SAMPLE Consistency.EnacConvergesToItsLimitAndNotToTheNaturalGradient
               Consistency.ByDefaultARegressionGetsWellMoreEpisodesThanUnknowns
               Consistency.NacsCriticConvergesToTheCompatibleWeights
               EpisodeControls.OnTheCartPoleACorrectEstimatorPassesAtFivePercent
               Verdict.OnAFiniteMdpReinforceIsRightAndALongGradientIsNot Verdict.RealisticBugsFail
               Verdict.TheBiasIntervalCoversTheTrueBias
               Verdict.CorrectEstimatorsPass Problem.EpisodicMdpVerdicts
               Problem.DiscountedMdpVerdicts Problem.TheReachingTaskGivesVerdictsAgainstItsClosedForm
               ParameterisedProblem.NatgradsEstimatorsGiveTheSameVerdictsThroughTheGeneralPath
               ParameterisedProblem.VerdictsInAFullCovarianceAndOnASubsetOfTheParameters
               SamplerCheck.RealisticSimulatorBugsFail SamplerCheck.TheModelsOwnEpisodesPass
               OwnSampler.EstimatorVerdictsOnTheUsersEpisodesAgainstTheModelsTargets
               MdpPolicyProblem.AGibbsPolicyTabulatedGetsTheSameVerdicts
               MdpPolicyProblem.ANeuralPolicysEstimatorsAreJudgedAgainstItsExactGradient
               MdpSamplerCheck.TheModelsOwnEpisodesPass MdpSamplerCheck.RealisticSimulatorBugsFail
  LINK natgrad::verify_reaching)
natgrad_test_program(experiments
  UNITS angle_sweep arm_reaching learners reaching_learner critic_information options
  LARGE_SAMPLE CartPoleExperiment.DrawsAsManyInitialPoliciesAsTheCommandLineAllows
               NacLearner.ReachesTheOptimumWhenTheCriticIsExact
  LINK natgrad_app_experiments natgrad::verify OpenMP::OpenMP_CXX)
natgrad_test_program(report UNITS report LINK natgrad_app_report simdjson::simdjson OpenMP::OpenMP_CXX)

# The tree: the layering of docs/architecture.md, on the tree and against planted violations;
# every C++ file formatted by .clang-format.
add_test(NAME layering
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME format COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check_format.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(layering format PROPERTIES LABELS fast)

add_subdirectory(cli)
add_subdirectory(install)

# The tests under mpirun (mpi/, petsc/): their environment (root may start mpirun here; the
# ranks of one machine talk through shared memory, which spares each job 0.2 s of probing
# for network transports), and
# natgrad_rank_tests(<name> <program>), <program> on 1, 2 and 3 ranks as the tests <name>_1 …
# <name>_3 (labels `fast;mpi`; PROCESSORS: a test on K ranks holds K of CTest's slots).
set(NATGRAD_MPI_ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader)
function(natgrad_rank_tests name program)
  foreach(ranks 1 2 3)
    add_test(NAME ${name}_${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:${program}>
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(${name}_${ranks} PROPERTIES LABELS "fast;mpi" PROCESSORS ${ranks}
                         ENVIRONMENT "${NATGRAD_MPI_ENVIRONMENT}")
  endforeach()
endfunction()
if(TARGET natgrad_mpi)
  add_subdirectory(mpi)
endif()
if(TARGET natgrad_petsc)
  add_subdirectory(petsc)
endif()
