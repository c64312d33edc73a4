# A quick fouling regime map (bench/fouling.sh): overlaid on config/config.yaml with
#   snakemake --configfile config/config.yaml config/fouling_quick.yaml results/fouling/main/outcomes.csv
# 3 batches x 4 speeds x 4 impacts on the same bed as the full map.
fouling:
  speeds: {min: 0.05, max: 5.0, n: 4}
  ensemble: 4
