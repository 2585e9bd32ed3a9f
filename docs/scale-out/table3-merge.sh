REFLEX_NAV=${REFLEX_NAV:-target/release/reflex-nav}
"$REFLEX_NAV" experiment merge "${OUT:-results/table3-parts}" --out "${MERGED:-results/table3}"
