# Sourced by scripts/demo.sh after the split: trains the five methods with demo-sized settings
# over several seeds and prints table 1 (Markdown) with the paper's numbers beside it.
# PAIRLAB_DEMO_SEEDS (default 3) and PAIRLAB_DEMO_EPOCHS (default 20) shorten or lengthen it.
# PAIRLAB_DEMO_LABELS (default simulator) names the labels: the demo has no annotator, so it
# asks for the simulator's ground truth explicitly; "suggested" trains on the stored
# suggestions instead, as a lab that accepts every suggestion unchecked would.
seeds=${PAIRLAB_DEMO_SEEDS:-3}
epochs=${PAIRLAB_DEMO_EPOCHS:-20}
labels=${PAIRLAB_DEMO_LABELS:-simulator}
case "$labels" in
  simulator) step "labels: the simulator's ground truth (--labels simulator); a real study has none and uses its annotators' (--labels adjudicated-or-sole) or the suggestions (--labels suggested)" ;;
  suggested) step "labels: the stored suggestions, accepted as they are (--labels suggested), as an annotator who accepts every suggestion would" ;;
  *) step "labels: $labels" ;;
esac
for seed in $(seq 1 "$seeds"); do
  for method in vogt lstm-abs lstm-rel proposed no-residual; do
    step "training $method, seed $seed ($epochs epochs at most)"
    "$pairlab" train "$study" --method "$method" --split paper --epochs "$epochs" --seed "$seed" \
      --labels "$labels"
  done
done
step "table 1 (test split, mean ± sd over $seeds seeds)"
"$pairlab" report "$study" --split paper
