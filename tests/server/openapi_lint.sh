#!/bin/sh
# schema/openapi.yaml under Redocly's recommended rules with warnings as errors (@redocly/cli, a dev
# dependency of client/web installed by `npm ci`). Exit 77 (skipped) when it is not installed.
source_dir=$1
cli="$source_dir/client/web/node_modules/@redocly/cli/bin/cli.js"
if [ ! -f "$cli" ]; then
  echo "@redocly/cli not installed (make deps): skipped"
  exit 77
fi
# Offline and quiet: no usage data, no update check.
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true
exec node "$cli" lint --extends=recommended-strict "$source_dir/schema/openapi.yaml"
