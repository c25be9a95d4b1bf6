# A release: pushing a tag vX.Y.Z checks that it is manifest.json's version (and that the card's
# package, the preprocessor and CHANGELOG.md agree), builds roomcanvas.zip, the zip HACS installs
# (hacs.json: zip_release, filename), and attaches it to the tag's GitHub release with the
# changelog entry as its notes. See docs/releasing.md.
name: Release

on:
  push:
    tags: ["v*"]

permissions:
  contents: write

jobs:
  release:
    name: roomcanvas.zip
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v6
      - uses: actions/setup-python@v6
        with:
          python-version: "3.13"
      - name: Check the versions and the tag, build the zip
        run: scripts/release build --tag "$GITHUB_REF_NAME"
      - name: Attach the zip to the release
        env:
          GH_TOKEN: ${{ github.token }}
          TAG: ${{ github.ref_name }}
        run: |
          if gh release view "$TAG" >/dev/null 2>&1; then
            gh release upload "$TAG" artifacts/release/roomcanvas.zip --clobber
          else
            gh release create "$TAG" artifacts/release/roomcanvas.zip \
              --title "$TAG" --notes-file artifacts/release/notes.md
          fi
