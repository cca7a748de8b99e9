# OpenAPI lint of ../../openapi.yaml (ctest: openapi_lint): every rule of
# the recommended set, warnings as errors.
extends:
  - recommended-strict
