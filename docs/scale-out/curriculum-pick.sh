REFLEX_NAV=${REFLEX_NAV:-target/release/reflex-nav}
"$REFLEX_NAV" train --curriculum "${CURRICULUM:-config/curriculum/general.yaml}" \
  --pick "${OUT:-results/general-seeds}" --validation "${VALIDATION:-500000,200}" \
  --out "${MODEL:-results/general.yaml}"
