# What Home Assistant and HACS check before they take an integration: hassfest (the manifest,
# translations, services, quality scale) and the HACS action (hacs.json and the repository).
# Both need the network; tests/integration/test_package_metadata.py checks the same rules offline
# and tests/test_repository.py that this workflow calls both.
name: Validate

on:
  push:
    branches: [main]
  pull_request:
  schedule:
    # Weekly: both checks learn new rules with Home Assistant's releases.
    - cron: "17 4 * * 1"
  workflow_dispatch:

permissions:
  contents: read

jobs:
  hassfest:
    name: hassfest
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v6
      - uses: home-assistant/actions/hassfest@master

  hacs:
    name: HACS
    runs-on: ubuntu-latest
    steps:
      - uses: hacs/action@main
        with:
          category: integration
          # The brand images are not submitted yet (quality_scale.yaml: brands is todo).
          ignore: brands
