# Checks before each commit, with the repository's own tools as scripts/setup installs them
# (.venv and frontend/node_modules): every hook is local, so pre-commit downloads nothing.
#   pre-commit install            once per clone
#   pre-commit run --all-files    every hook on every file
# scripts/test runs the same checks and every test; CI runs scripts/test.
repos:
  - repo: local
    hooks:
      - id: ruff-format
        name: ruff format
        entry: .venv/bin/ruff format
        language: system
        types_or: [python, pyi]
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check --fix
        language: system
        types_or: [python, pyi]
      - id: mypy
        name: mypy --strict
        # The paths of scripts/test's mypy check (tests/test_repository.py keeps them equal).
        entry: .venv/bin/mypy --strict custom_components/roomcanvas preprocess/src scripts/roomcanvas_demo scripts/roomcanvas_release.py
        language: system
        types_or: [python, pyi]
        pass_filenames: false
      - id: prettier
        name: prettier (card)
        entry: npm --prefix frontend run --silent format:check
        language: system
        files: ^frontend/
        pass_filenames: false
      - id: eslint
        name: eslint (card)
        entry: npm --prefix frontend run --silent lint
        language: system
        files: ^frontend/
        pass_filenames: false
      - id: tsc
        name: tsc --noEmit (card)
        entry: npm --prefix frontend run --silent typecheck
        language: system
        files: ^frontend/
        pass_filenames: false
