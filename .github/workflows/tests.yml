# Every check of the repository, as CI runs it: .ci/run, which runs scripts/test on both Home
# Assistant legs (2025.4.4 on Python 3.13; the current release on Python 3.14 in a Debian chroot,
# which needs root). scripts/setup installs the rest; Playwright drives the Chromium from apt and
# never downloads a browser.
name: Tests

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: tests-${{ github.ref }}
  cancel-in-progress: true

jobs:
  test:
    name: scripts/test
    runs-on: ubuntu-24.04
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v6
      - uses: actions/setup-python@v6
        with:
          python-version: "3.13"
      - uses: actions/setup-node@v6
        with:
          node-version: "22"
      - name: Chromium, faketime and debootstrap from apt
        run: |
          sudo apt-get update
          sudo DEBIAN_FRONTEND=noninteractive apt-get install -y \
            chromium faketime debootstrap debian-archive-keyring
          # The tests expect the browser at /usr/bin/chromium (CHROMIUM_PATH overrides it).
          if [ ! -x /usr/bin/chromium ]; then
            sudo ln -s "$(command -v chromium || command -v chromium-browser)" /usr/bin/chromium
          fi
      - name: .ci/run
        # As root, with the Python and Node.js set up above on the path.
        run: sudo env "PATH=$PATH" CI=true .ci/run
      - name: Screenshots and logs
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: artifacts
          path: artifacts/
          if-no-files-found: ignore
