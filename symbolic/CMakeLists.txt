# Computer algebra: derivations, proofs, errata and the code generator. An OBJECT library so that
# every law file's self-registration is linked in.
add_library(etalon_symbolic OBJECT
  quaternion.cpp
  straight_line_program.cpp
  controlled_body.cpp
  unit_sphere.cpp
  reference_form.cpp
  law.cpp
  law_steps.cpp
  closed_loop_proof.cpp
  derivation.cpp
  errata.cpp
  codegen.cpp
  characteristic_polynomial.cpp  # det(s²E + s m(p) + m(q)) = quartic², sec. 3.2
  laws/law_5_1_5_6.cpp
  laws/law_5_7_5_12.cpp
)
etalon_stage_include_root(etalon_symbolic symbolic)  # not generated/ (it writes it, never includes it)
target_link_libraries(etalon_symbolic PUBLIC PkgConfig::GINAC)
