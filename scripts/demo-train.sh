# Sourced by scripts/demo.sh after the split: trains the five methods with demo-sized settings
# over several seeds and prints table 1 (Markdown) with the paper's numbers beside it.
# PAIRLAB_DEMO_SEEDS (default 3) and PAIRLAB_DEMO_EPOCHS (default 20) shorten or lengthen it.
seeds=${PAIRLAB_DEMO_SEEDS:-3}
epochs=${PAIRLAB_DEMO_EPOCHS:-20}
for seed in $(seq 1 "$seeds"); do
  for method in vogt lstm-abs lstm-rel proposed no-residual; do
    step "training $method, seed $seed ($epochs epochs at most)"
    "$pairlab" train "$study" --method "$method" --split paper --epochs "$epochs" --seed "$seed"
  done
done
step "table 1 (test split, mean ± sd over $seeds seeds)"
"$pairlab" report "$study" --split paper
