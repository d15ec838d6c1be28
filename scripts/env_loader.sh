#!/usr/bin/env bash
# roslaunch's env-loader for a node on another machine (<machine env-loader=...>): the project's environment, then
# the node. The project must be set up at the same path there (make setup).
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/scripts/env.sh"
exec "$@"
