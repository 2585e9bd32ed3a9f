REFLEX_NAV=${REFLEX_NAV:-reflex-nav}
N=8
parallel -j 2 "$REFLEX_NAV" experiment table3 --runs 20 --seed 1 --threads 1 \
  --shard {}/$N --out target/table3-parts ::: $(seq 0 $((N - 1)))
"$REFLEX_NAV" experiment merge target/table3-parts --out target/table3
