# Flight library: Eigen only, law math from generated/. No GiNaC, no simulator.
add_library(etalon_runtime
  # sources are listed here, one concept per file
  require.cpp             # input checks with messages naming the bad value
  quaternion.cpp          # Eigen <-> scalar-first arrays, unit check, exact exponential
  scalar_gains.cpp        # p0, q0 and the regime (3.1)/(3.3)/(3.5)
  inertia_tensor.cpp      # validated symmetric positive-definite J
  algorithm.cpp           # delta (5.1)-(5.6) / Delta (5.7)-(5.12)
  program_motion.cpp      # program sample, interface, rest program
  coning_program.cpp      # closed-form time-varying program satisfying (4.1)
  law_kernel.cpp          # checked front end of generated/law_*.hpp
  exact_transient.cpp     # (3.1)-(3.7) and the error quaternions N, N*
  rigid_body.cpp          # kinematics (5.1) and Euler's equations of the plant
  closed_loop.cpp         # continuous closed-loop simulation (Odeint)
  onboard_controller.cpp  # sec. 5 algorithm at a finite rate
  onboard_loop.cpp        # sampled closed-loop simulation of the controller
  quaternion_roots.cpp    # roots of (3.9) by (3.10)-(3.13) in the canonical axes
  quaternion_transient.cpp  # (3.8) and the repeated-root form, quaternion gains
  stability.cpp           # the three stability tests of sec. 3.2, the 8x8 form of (1.11)
  modal_design.cpp        # gains from chosen quaternion roots / matrix-form eigenvalues
  gain_design.cpp         # p0, q0 from zeta/omega_n, settling time and overshoot (exact transient)
  transient_peaks.cpp     # peak rate error, |eps_X|, |U_X| along the exact transient
  limit_design.cpp        # fastest settling within peak limits
)
target_include_directories(etalon_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(etalon_runtime PUBLIC etalon_generated Eigen3::Eigen PRIVATE Boost::headers)
