# Computer algebra: derivations, proofs, errata and the code generator. An OBJECT library so that
# every law file's self-registration is linked in. A law is a file in laws/, found here without an
# edit (CONFIGURE_DEPENDS re-globs when a file is added).
file(GLOB law_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/laws/law_*.cpp)
add_library(etalon_symbolic OBJECT
  quaternion.cpp
  helper_faults.cpp      # deliberate faults in the shared helpers, for the prover's tests
  algebra_anchors.cpp    # fixed values of the algebra and of (1.1)-(1.4)
  straight_line_program.cpp
  law_shape.cpp          # error variable, gain structure, controller states
  kernel_interface.cpp   # the generated kernels' arguments, described once
  controlled_body.cpp
  unit_sphere.cpp
  reference_form.cpp     # (1.1)-(1.4)
  error_coordinates.cpp  # n, d and the lemmas (L2), (L3) (docs/math.md §9)
  law.cpp                # the catalogue: ids from equation numbers, numeric order
  law_steps.cpp
  closed_loop_proof.cpp
  derivation.cpp
  errata.cpp
  errata_table.cpp       # one table for secs. 1, 2, 5
  latex_form.cpp         # the errata's formulas as LaTeX with the paper's symbols
  errata_document.cpp    # the errata table as a LaTeX and a Markdown document
  special_case.cpp       # the scalar laws as the quaternion-gain laws at (2.10)
  reference_form_equivalence.cpp  # sec. 1: (1.3) <=> (1.7) <=> (1.11) <=> (1.15), ...
  codegen.cpp
  characteristic_polynomial.cpp  # det(s²E + s m(p) + m(q)) = quartic², sec. 3.2
  program_equations.cpp  # sec. 4: program motions and (4.4), (4.5) against (4.1)
  ${law_files}
)
etalon_stage_include_root(etalon_symbolic symbolic)  # not generated/ (it writes it, never includes it)
target_link_libraries(etalon_symbolic PUBLIC PkgConfig::GINAC)
