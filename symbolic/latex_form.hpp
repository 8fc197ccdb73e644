#pragma once
// The errata's formulas as LaTeX with the paper's symbols: GiNaC's LaTeX printer over the
// project's symbol names mapped to the paper's (lambda2 → λ₂, nu_star_1 → ν*₁, omegaz3 → ω°_Z3,
// d1 → δω_ξ1 or Δω_X1 by the law's error variable, …). A difference is read back from the text
// `etalon errata` writes (GiNaC's own syntax, so a row read from --errata-json renders the same)
// and, when it is too long to read, also shown reduced on the unit spheres and collected by its
// rate terms (rate errors, ω_X, μ̇), each coefficient factored.
#include "symbolic/quaternion.hpp"

#include <optional>
#include <string>
#include <vector>

namespace etalon::symbolic {

// Which frame the error coordinates n, d of a difference belong to (error_coordinates.hpp):
// δ laws n = ν, d = δω_ξ; Δ laws n = ν*, d = Δω_X; unknown: n, d as such.
enum class ErrorFrame { unknown, delta, Delta };

// The paper's TeX for one of the project's symbol names; an unknown name is written upright with
// its underscores escaped (a name read from a file never becomes TeX commands).
std::string tex_name(const std::string& name, ErrorFrame frame = ErrorFrame::unknown);

// `e` as LaTeX (math mode body) with tex_name() for every symbol.
std::string latex_form(const ex& e, ErrorFrame frame = ErrorFrame::unknown);

// A difference's component longer than this (in TeX) is also shown collected; a printed formula is
// (and the derivation's form) shown as written up to kPrintedReadableAbove.
inline constexpr std::size_t kReadableAbove = 160;
inline constexpr std::size_t kPrintedReadableAbove = 1200;

// One component of a formula: its label ("1" for "[1] …", a symbol's name for "[delta_eps_0] …",
// "" for a scalar) and its LaTeX.
struct LatexComponent {
  std::string label;
  std::string full;       // the formula as written
  std::string readable;   // on the unit spheres, collected by rate terms; == full when that is short
  std::string lead;       // what precedes it: "[1]\;", "\delta\varepsilon_{X1} = " or ""
};

// A formula as `etalon errata` writes it ("expr", "[0] expr; [1] expr; …" or
// "[delta_eps_0] expr; …" with the components' symbols), parsed back and rendered; nullopt when it
// is not such a text (e.g. "lacks C(v)", or too long to parse).
// `readable_above`: the length of a component's TeX above which readable is computed.
std::optional<std::vector<LatexComponent>> latex_components(const std::string& text,
                                                            ErrorFrame frame = ErrorFrame::unknown,
                                                            std::size_t readable_above = kReadableAbove);

// The longest formula text latex_components reads (a longer one is reported, not typeset).
inline constexpr std::size_t kLongestFormulaText = 20000;

// Whether a rendered difference is too long to read in full (then readable is shown first).
bool too_long_to_read(const std::vector<LatexComponent>& components);

// Prose with formulas in it (a reading, a corrected formula's label: "mu*'' + mu*' o p* = 0",
// "delta omega_X in the last term") as alternating text and math pieces: Greek names, starred and
// primed quantities, ∘ (" o ") and × (" x ") become math; everything else stays text.
struct ProsePiece {
  bool math;
  std::string text;   // plain text (unescaped) or a LaTeX math body
};
std::vector<ProsePiece> prose_pieces(const std::string& prose);

// The frame of a law's error coordinates, by law id; unknown for a source that is not a law.
ErrorFrame error_frame_of(const std::string& source);

}  // namespace etalon::symbolic
