#!/usr/bin/env bash
# Stages the light files of a campaign directory (docs/RESULTS.md "The seed's experiments at full size"):
# everything `snakebot experiment` wrote there except what is rebuilt or too heavy for git -- replays and
# run pages (.gitignore) and the checkpoints of finished runs (each has its stopped.json instead; the
# checkpoint of an unfinished run is kept, so that the same command continues it on a fresh clone).
#
#   bash scripts/commit_campaign.sh [DIR]      (default results/full), then `git commit`
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-results/full}
[[ -d $dir ]] || { echo "commit_campaign: no directory $dir" >&2; exit 2; }
git add "$dir"
while IFS= read -r checkpoint; do
  run=$(dirname "$checkpoint")
  if [[ -f $run/stopped.json ]]; then
    git rm -q --cached --ignore-unmatch "$checkpoint"
  else
    git add -f "$checkpoint"  # an unfinished run: its checkpoint is how the campaign continues
  fi
done < <(find "$dir" -name checkpoint.json)
git status --short -- "$dir" | awk '{print $2}' | xargs -r du -ch 2>/dev/null | tail -1 | sed 's/^/commit_campaign: staged /'
