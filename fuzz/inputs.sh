# inputs.sh TARGET: prints the files a fuzz target starts from, one per line, from the project
# root: what it reads in the project (assets/, tests/data/), fuzz/seeds/TARGET/ (a real run's
# files) and fuzz/regressions/TARGET/ (inputs that once crashed).
set -euo pipefail
case "$1" in
  genome) ls assets/creatures/*/*.json tests/data/genomes/*.json tests/data/genomes/bad/*.json ;;
  species) ls assets/species/*.json ;;
  recording) ls tests/data/*.rec ;;
esac
for d in fuzz/seeds/"$1" fuzz/regressions/"$1"; do
  if [ -d "$d" ]; then find "$d" -type f | sort; fi
done
