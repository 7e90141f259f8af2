#!/usr/bin/env bash
# Installs the browser tests' npm packages (tests/browser: playwright-core,
# which drives Debian's chromium) from the committed lockfile with `npm ci`.
# Nothing is installed when node_modules already matches the lockfile; npm
# prefers its cache, so a warm cache needs no network. Works with Debian's
# nodejs 18 and npm 9.
set -euo pipefail
cd "$(dirname "$0")/../tests/browser"
if ! command -v npm > /dev/null; then echo "browser-deps: npm is missing (scripts/install-deps.sh installs it)" >&2; exit 1; fi
want=$(node -e 'console.log(require("./package-lock.json").packages["node_modules/playwright-core"].version)')
have=$(node -e 'try { console.log(require("./node_modules/playwright-core/package.json").version) } catch (e) { console.log("") }')
if [ "$want" = "$have" ]; then echo "browser-deps: playwright-core $have present"; exit 0; fi
npm ci --prefer-offline --no-audit --no-fund
