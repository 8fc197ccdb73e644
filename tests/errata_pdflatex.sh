#!/usr/bin/env bash
# `etalon errata --latex` compiles: the document typeset by pdflatex (Debian's texlive-latex-base),
# with no error and no overfull line. Skipped (exit 77) where pdflatex is not installed.
#   errata_pdflatex.sh ETALON WORK_DIR
set -u
etalon=$1 work=$2
if ! command -v pdflatex >/dev/null; then
  echo "errata_pdflatex: SKIPPED: pdflatex is not installed (Debian package texlive-latex-base; scripts/install-deps installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$etalon" errata --latex "$work/errata.tex" >/dev/null || { echo "errata_pdflatex: etalon errata --latex failed"; exit 1; }
# Fonts made on demand (mktexpk) go to the work directory, not the user's home.
export TEXMFVAR="$work/texmf-var"
( cd "$work" && pdflatex -interaction=nonstopmode -halt-on-error errata.tex >pdflatex.out 2>&1 ) ||
  { echo "errata_pdflatex: pdflatex failed:"; grep -A3 '^!' "$work/errata.log"; exit 1; }
pages=$(grep -o 'Output written on errata.pdf ([0-9]* pages' "$work/errata.log" | grep -o '[0-9]* pages')
[ -s "$work/errata.pdf" ] && [ -n "$pages" ] || { echo "errata_pdflatex: no errata.pdf"; exit 1; }
if grep -q '^Overfull' "$work/errata.log"; then
  echo "errata_pdflatex: overfull lines:"; grep -A1 '^Overfull' "$work/errata.log"; exit 1
fi
echo "errata_pdflatex: errata.pdf, $pages"
