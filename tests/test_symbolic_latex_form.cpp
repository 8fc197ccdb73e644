// The errata's formulas as LaTeX (symbolic/latex_form.hpp): the paper's symbols, a text that is not
// GiNaC's syntax refused, the same document whatever GiNaC's term order, and the collected form of
// a long difference equal to it on the unit spheres.
#define BOOST_TEST_MODULE symbolic_latex_form
#include <boost/test/unit_test.hpp>

#include "symbolic/latex_form.hpp"


using namespace etalon::symbolic;

BOOST_AUTO_TEST_CASE(project_names_are_the_papers_symbols) {
  BOOST_TEST(tex_name("lambda2") == "\\lambda_{2}");
  BOOST_TEST(tex_name("lambdap0") == "\\lambda^{\\circ}_{0}");
  BOOST_TEST(tex_name("nu_star_3") == "\\nu^{*}_{3}");
  BOOST_TEST(tex_name("omegaz1") == "\\omega^{\\circ}_{Z1}");
  BOOST_TEST(tex_name("omega0") == "\\omega_{0}");
  BOOST_TEST(tex_name("delta_omega_0") == "\\delta\\omega_{X1}");      // a step's components 0..2 are 1..3
  BOOST_TEST(tex_name("delta_omega_xi_2") == "\\delta\\omega_{\\xi3}");
  BOOST_TEST(tex_name("delta_u_xi_0") == "\\delta u_{\\xi1}");   // not the undefined \deltau
  BOOST_TEST(tex_name("Delta_u_2") == "\\Delta u_{X3}");
  BOOST_TEST(tex_name("q0") == "q_{0}");
  BOOST_TEST(tex_name("mu_dot2") == "\\dot{\\mu}_{2}");
  // The error coordinates by the law's frame (error_coordinates.hpp).
  BOOST_TEST(tex_name("d1", ErrorFrame::delta) == "\\delta\\omega_{\\xi1}");
  BOOST_TEST(tex_name("d1", ErrorFrame::Delta) == "\\Delta\\omega_{X1}");
  BOOST_TEST(tex_name("n2", ErrorFrame::Delta) == "\\nu^{*}_{2}");
  // An unknown name: upright, never TeX commands.
  BOOST_TEST(tex_name("x_\\input") == "\\mathrm{x\\_input}");
  BOOST_TEST((error_frame_of("law_2_17") == ErrorFrame::delta));
  BOOST_TEST((error_frame_of("law_2_22_2_23") == ErrorFrame::Delta));
  BOOST_TEST((error_frame_of("sec. 1") == ErrorFrame::unknown));
}

BOOST_AUTO_TEST_CASE(a_difference_reads_as_a_formula) {
  const auto parts = latex_components("[0] 0; [1] omega0*d1; [2] omega0*d2; [3] omega0*d3", ErrorFrame::Delta);
  BOOST_TEST_REQUIRE(parts.has_value());
  BOOST_TEST_REQUIRE(parts->size() == 4u);
  BOOST_TEST((*parts)[0].full == "0");
  BOOST_TEST((*parts)[1].label == "1");
  BOOST_TEST((*parts)[1].full == "{\\Delta\\omega_{X1}} {\\omega_{0}}");
  BOOST_TEST(!too_long_to_read(*parts));
  // A three-vector's [0]..[2] are the paper's components 1..3.
  const auto v = latex_components("[0] q0; [1] -1/2*q0; [2] q0^(-2)");
  BOOST_TEST_REQUIRE(v.has_value());
  BOOST_TEST((*v)[0].label == "1");
  BOOST_TEST((*v)[1].full == "-\\frac{1}{2} {q_{0}}");
  BOOST_TEST((*v)[2].full == "\\frac{1}{{{q_{0}}}^{2}}");
}

BOOST_AUTO_TEST_CASE(what_is_not_a_formula_is_refused) {
  BOOST_TEST(!latex_components("lacks C(v)").has_value());   // a function call
  BOOST_TEST(!latex_components("x\\input{y}").has_value());
  BOOST_TEST(!latex_components("2^(123456789)").has_value());  // no huge number computed
  BOOST_TEST(!latex_components("[1] x; garbage").has_value());
  BOOST_TEST(!latex_components("").has_value());
}

BOOST_AUTO_TEST_CASE(the_order_of_terms_is_the_texts_not_ginacs) {
  // The same polynomial built in two orders prints the same.
  BOOST_TEST(latex_components("b*a+c-2*a*d")->at(0).full == latex_components("-2*d*a+c+a*b")->at(0).full);
}

BOOST_AUTO_TEST_CASE(a_long_difference_is_collected_and_equal_on_the_spheres) {
  // ω0 times a rotated rate error (the shape of the (2.15) erratum): long in full, collected by
  // the rate terms d1..d3, each coefficient a factored polynomial of λ.
  const std::string text =
      "[1] 2*lambda0*omega0*d2*lambda3+2*omega0*lambda1*d3*lambda3-2*omega0*lambda3^2*d1-2*lambda0*omega0*d3*lambda2"
      "+omega0*d1-2*omega0*lambda2^2*d1+2*omega0*d2*lambda1*lambda2";
  const auto parts = latex_components(text, ErrorFrame::delta);
  BOOST_TEST_REQUIRE(parts.has_value());
  BOOST_TEST(too_long_to_read(*parts));
  const std::string& r = (*parts)[0].readable;
  BOOST_TEST(r.size() < (*parts)[0].full.size());
  // One term per rate component, each written once.
  for (const char* d : {"{\\delta\\omega_{\\xi1}}", "{\\delta\\omega_{\\xi2}}", "{\\delta\\omega_{\\xi3}}"}) {
    const auto at = r.find(d);
    BOOST_TEST((at != std::string::npos && r.find(d, at + 1) == std::string::npos), d << " in " << r);
  }
  BOOST_TEST(r.find("1 -2 {{\\lambda_{2}}}^{2} -2 {{\\lambda_{3}}}^{2}") != std::string::npos, r);
}

BOOST_AUTO_TEST_CASE(prose_keeps_its_words_and_types_its_quantities) {
  const auto pieces = prose_pieces("mu*'' + mu*' o p* = 0 (operand order of (1.4))");
  BOOST_TEST_REQUIRE(pieces.size() >= 2u);
  BOOST_TEST(pieces[0].math);
  BOOST_TEST(pieces[0].text == "\\mu^{*\\prime\\prime} + \\mu^{*\\prime} \\circ p^{*}");
  BOOST_TEST(!pieces.back().math);
  BOOST_TEST(pieces.back().text == " = 0 (operand order of (1.4))");
  const auto delta = prose_pieces("with delta omega_X in the last term");
  BOOST_TEST_REQUIRE(delta.size() == 3u);
  BOOST_TEST(delta[1].text == "\\delta\\omega_{X}");
}
