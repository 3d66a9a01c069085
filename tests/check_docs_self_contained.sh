#!/usr/bin/env bash
# The README, data/README.md and docs/*.md of a clean clone must refer to nothing outside the
# repository and describe the product, not how it was made:
# - no mention of the project's private notes (the word SPEC, as in SPEC.md or "SPEC §2"), of a
#   section sign (§: a reference to numbered notes the reader does not have; the paper's
#   sections are "Sec. N") or of the folder beside the clone (../shared);
# - no words of the development process: issue(s), session(s), agent(s), "this round" and the
#   like ("the last round", "round 3"), "trimmed since", TODO, FIXME; the ordinary senses of
#   round stay allowed (round(x/Delta), rounded, rounding, round-off, round trip, "in rounds");
# - every relative Markdown link `](path)` must name a file or folder inside the repository that
#   exists.
# Usage: check_docs_self_contained.sh [REPOSITORY_ROOT]   (default: this script's ../)
# Prints each problem as FILE:LINE: reason, and exits 1 if there is any.
set -uo pipefail

root=$(cd "${1:-$(dirname "$0")/..}" && pwd -P) || exit 2
cd "$root" || exit 2

files=(README.md data/README.md)
for page in docs/*.md; do [[ -e $page ]] && files+=("$page"); done

status=0
problem() {  # file line reason
  echo "$1:$2: $3"
  status=1
}

for file in "${files[@]}"; do
  if [[ ! -f $file ]]; then
    problem "$file" 0 "missing"
    continue
  fi
  # SPEC as a word (not SPECIFIC, SPECIAL_NUMBERS), and the folder beside the clone.
  while IFS=: read -r line _; do
    problem "$file" "$line" "mentions SPEC, which does not ship with the repository"
  done < <(grep -nw 'SPEC' "$file")
  while IFS=: read -r line _; do
    problem "$file" "$line" "refers to ../shared, outside the repository"
  done < <(grep -nF '../shared' "$file")
  while IFS=: read -r line _; do
    problem "$file" "$line" "has a section sign (§): name the page or the paper's Sec. N instead"
  done < <(grep -nF '§' "$file")
  # Development words, case-insensitive, as words (not "issued", "rounded", "round(").
  development='\b(issues?|sessions?|agents?|todo|fixme)\b'
  development+='|\b(this|that|the last|the previous|the next|an earlier|a later|each|every) round\b'
  development+='|\bround [0-9]|\b(trimmed|cut|shrunk) since\b|\bsince (trimmed|cut)\b'
  while IFS=: read -r line text; do
    word=$(grep -oiE "$development" <<<"$text" | head -n 1)
    problem "$file" "$line" "uses a word of the development process ('$word'): describe the product"
  done < <(grep -niE "$development" "$file")

  # Relative links: ](target) or ](target "title"); web links and in-page anchors are not files.
  dir=$(dirname "$file")
  while IFS= read -r hit; do
    line=${hit%%:*}
    target=${hit#*:](}
    target=${target%)}
    case $target in
      http://* | https://* | mailto:* | '#'*) continue ;;
    esac
    path=${target%%#*}
    if [[ $path == /* ]]; then
      problem "$file" "$line" "link to $target is an absolute path, outside the repository"
      continue
    fi
    if [[ ! -e $dir/$path ]]; then
      problem "$file" "$line" "link to $target: no such file in the repository"
      continue
    fi
    [[ $path == *..* ]] || continue  # only a way up can leave the repository
    resolved=$(cd "$(dirname "$dir/$path")" && pwd -P)
    if [[ $resolved != "$root" && $resolved != "$root"/* ]]; then
      problem "$file" "$line" "link to $target leaves the repository"
    fi
  done < <(grep -no '\]([^) ]*' "$file")
done

if ((status == 0)); then
  echo "${#files[@]} files (README.md, data/README.md, docs/*.md) refer to nothing outside the repository"
fi
exit $status
