#!/usr/bin/env bash
# Every subcommand that `skyeditor --help` lists has a section and an example in docs/cli.md:
#   docs_check.sh SKYEDITOR DOCS_CLI_MD [COMMAND_TO_DROP]
# A section is a heading naming `skyeditor COMMAND`; an example a line `$ skyeditor COMMAND ...`.
# COMMAND_TO_DROP removes that command's example lines from a copy first (the check's own test: it must fail).
set -u
bin=$1 docs=$2 drop=${3:-}
text=$(cat "$docs") || exit 2
[ -n "$drop" ] && text=$(grep -Ev "^\\\$ skyeditor $drop( |\$)" <<<"$text")
commands=$("$bin" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }')
[ -n "$commands" ] || { echo "FAIL: skyeditor --help lists no subcommands"; exit 1; }
status=0
for command in $commands; do
  grep -Eq "^#+ .*\`skyeditor $command( |\`)" <<<"$text" || { echo "FAIL: no section for skyeditor $command"; status=1; }
  grep -Eq "^\\\$ skyeditor $command( |\$)" <<<"$text" || { echo "FAIL: no example of skyeditor $command"; status=1; }
done
[ "$status" -eq 0 ] && echo "ok: every command ($(tr '\n' ' ' <<<"$commands")) has a section and an example"
exit "$status"
