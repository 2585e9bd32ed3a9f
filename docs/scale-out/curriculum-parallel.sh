REFLEX_NAV=${REFLEX_NAV:-reflex-nav}
CURRICULUM=${CURRICULUM:-config/curriculum/general.yaml}
parallel -j 2 "$REFLEX_NAV" train --curriculum "$CURRICULUM" --seeds 1,8 --threads 1 \
  --shard {}/8 --out target/seeds ::: $(seq 0 7)
