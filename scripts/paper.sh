#!/usr/bin/env bash
# The paper's job is `loopscope paper` (cli/paper_command.h); kept for scripts/checks that call this.
exec "${1:-build/cli/loopscope}" paper --out "${2:-outputs/paper}"
