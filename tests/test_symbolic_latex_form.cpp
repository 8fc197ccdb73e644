// The errata's formulas as LaTeX (symbolic/latex_form.hpp): the paper's symbols, a text that is not
// GiNaC's syntax refused, the same document whatever GiNaC's term order, and the collected form of
// a long difference equal to it on the unit spheres.
#define BOOST_TEST_MODULE symbolic_latex_form
#include <boost/test/unit_test.hpp>

#include "symbolic/latex_form.hpp"

#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

using namespace etalon::symbolic;

namespace {

// A rendered formula read back into GiNaC (the test's own reader, for the TeX latex_form prints):
// each symbol's tex_name() becomes its name, \frac{a}{b} (a)/(b), \left( \right) and the
// grouping braces parentheses, and juxtaposition a product.
ex from_latex(std::string tex, const std::vector<std::string>& names, ErrorFrame frame, GiNaC::symtab& symbols) {
  auto replace_all = [&tex](const std::string& from, const std::string& to) {
    for (std::size_t at = tex.find(from); at != std::string::npos; at = tex.find(from, at + to.size()))
      tex.replace(at, from.size(), to);
  };
  for (const std::string& name : names) replace_all("{" + tex_name(name, frame) + "}", " " + name + " ");
  replace_all("\\left(", "(");
  replace_all("\\right)", ")");
  // \frac{a}{b}: the two groups by matching braces.
  auto group_end = [&tex](std::size_t open) {
    int depth = 0;
    for (std::size_t i = open; i < tex.size(); ++i) {
      depth += tex[i] == '{' ? 1 : tex[i] == '}' ? -1 : 0;
      if (depth == 0) return i;
    }
    throw std::runtime_error("unbalanced braces in " + tex);
  };
  for (std::size_t at = tex.find("\\frac{"); at != std::string::npos; at = tex.find("\\frac{")) {
    const std::size_t a = at + 5, a_end = group_end(a), b_end = group_end(a_end + 1);
    tex = tex.substr(0, at) + "((" + tex.substr(a + 1, a_end - a - 1) + ")/(" +
          tex.substr(a_end + 2, b_end - a_end - 2) + "))" + tex.substr(b_end + 1);
  }
  replace_all("{", "(");
  replace_all("}", ")");
  // Tokens; a product where an operand (name, number, ")") is followed by one ("(", name, number).
  std::string out;
  bool operand_before = false;
  for (std::size_t i = 0; i < tex.size();) {
    const char c = tex[i];
    if (c == ' ') { ++i; continue; }
    const bool starts_operand = c == '(' || std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    if (starts_operand && operand_before) out += '*';
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      while (i < tex.size() && (std::isalnum(static_cast<unsigned char>(tex[i])) || tex[i] == '_')) out += tex[i++];
      operand_before = true;
      continue;
    }
    if (c == '\\') throw std::runtime_error("unread TeX command at " + tex.substr(i));
    out += c;
    operand_before = c == ')';
    ++i;
  }
  GiNaC::parser reader(symbols, true);  // only the formula's own symbols
  return reader(out);
}

// A rational point of the unit sphere S³ (inverse stereographic projection of (a, b, c)).
std::vector<GiNaC::numeric> sphere_point(const GiNaC::numeric& a, const GiNaC::numeric& b, const GiNaC::numeric& c) {
  const GiNaC::numeric s = a * a + b * b + c * c;
  return {(s - 1) / (s + 1), 2 * a / (s + 1), 2 * b / (s + 1), 2 * c / (s + 1)};
}

// full and readable of each component read back: full is the text's formula identically, and
// readable equals it at rational points of the λ sphere (exactly); `needs_sphere`: readable used
// |λ| = 1, so the two differ off the sphere.
void check_equal_on_the_sphere(const std::string& text, bool needs_sphere, std::size_t readable_above = kReadableAbove) {
  const std::vector<std::string> names{"lambda0", "lambda1", "lambda2", "lambda3", "omega0", "d1", "d2", "d3"};
  GiNaC::symtab symbols;
  for (const std::string& n : names) symbols[n] = GiNaC::symbol(n);
  const auto parts = latex_components(text, ErrorFrame::delta, readable_above);
  BOOST_TEST_REQUIRE(parts.has_value());
  BOOST_TEST_REQUIRE(parts->size() == 1u);
  const LatexComponent& c = parts->front();
  BOOST_TEST_REQUIRE(c.readable != c.full);   // the collected form was made
  const ex written = GiNaC::parser(symbols, true)(text.substr(text.find(']') + 1));
  const ex full = from_latex(c.full, names, ErrorFrame::delta, symbols);
  const ex readable = from_latex(c.readable, names, ErrorFrame::delta, symbols);
  BOOST_TEST(GiNaC::expand(full - written).is_zero(), "full " << c.full);
  BOOST_TEST(GiNaC::expand(readable - written).is_zero() != needs_sphere, "readable " << c.readable);
  int points = 0;
  for (int i = -2; i <= 2; ++i)
    for (int j = 1; j <= 3; ++j) {
      const std::vector<GiNaC::numeric> l = sphere_point(GiNaC::numeric(i, 3), GiNaC::numeric(j, 2), GiNaC::numeric(j - i, 5));
      BOOST_TEST_REQUIRE((l[0] * l[0] + l[1] * l[1] + l[2] * l[2] + l[3] * l[3] - 1).is_zero());
      GiNaC::exmap at;
      for (int k = 0; k < 4; ++k) at[symbols["lambda" + std::to_string(k)]] = l[static_cast<std::size_t>(k)];
      at[symbols["omega0"]] = GiNaC::numeric(7, 3);
      at[symbols["d1"]] = GiNaC::numeric(i + 5, 4);
      at[symbols["d2"]] = GiNaC::numeric(-j, 7);
      at[symbols["d3"]] = GiNaC::numeric(3, i + 11);
      const ex gap = GiNaC::expand((readable - written).subs(at));
      BOOST_TEST(gap.is_zero(), "readable - written = " << gap << " at lambda (" << l[0] << ", " << l[1] << ", "
                                                         << l[2] << ", " << l[3] << ")");
      ++points;
    }
  BOOST_TEST(points == 15);
}

}  // namespace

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
  // Read back: the written formula identically, so equal on the spheres too.
  check_equal_on_the_sphere(text, false);
  // A difference whose collected form uses |λ| = 1 (λ0² + |λ_v|² = 1, λ0³ = λ0 (1 − |λ_v|²)): equal on
  // the sphere only.
  check_equal_on_the_sphere("[1] lambda0^2*d1+lambda1^2*d1+lambda2^2*d1+lambda3^2*d1+omega0*lambda0^3*d2"
                            "-3/2*lambda1*lambda0*d3*omega0+2*lambda0^2*lambda3*omega0*d3",
                            true, 10);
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
