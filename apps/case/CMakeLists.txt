# Case files: TOML reading, validation, --set overrides.
