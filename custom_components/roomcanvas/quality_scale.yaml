# Integration Quality Scale: every rule, with done, todo or exempt (and why).
rules:
  # Bronze
  action-setup: done
  appropriate-polling:
    status: exempt
    comment: Nothing is polled; room values follow state change events. The simulated sensors step a model of the home once a minute.
  brands:
    status: todo
    comment: Brand images are not submitted yet.
  common-modules: done
  config-flow: done
  config-flow-test-coverage: done
  dependency-transparency: done
  docs-actions: done
  docs-conditions:
    status: exempt
    comment: The integration provides no conditions.
  docs-high-level-description: done
  docs-installation-instructions: done
  docs-removal-instructions: done
  docs-triggers:
    status: exempt
    comment: The integration provides no triggers.
  entity-event-setup: done
  entity-unique-id: done
  has-entity-name: done
  runtime-data: done
  test-before-configure: done
  test-before-setup: done
  unique-config-entry: done

  # Silver
  action-exceptions: done
  config-entry-unloading: done
  docs-configuration-parameters: done
  docs-installation-parameters: done
  entity-unavailable: done
  integration-owner: done
  log-when-unavailable:
    status: exempt
    comment: Values come from other entities; which sources are left out and why is shown in each room's attributes, and a repair issue names bound entities that are gone.
  parallel-updates: done
  reauthentication-flow:
    status: exempt
    comment: The integration connects to no service and holds no credentials.
  test-coverage: done

  # Gold
  devices: done
  diagnostics: done
  discovery:
    status: exempt
    comment: A home is a bundle of files made by the preprocessor; there is nothing on the network to discover.
  discovery-update-info:
    status: exempt
    comment: The integration is not discovered.
  docs-data-update: done
  docs-examples: done
  docs-known-limitations: done
  docs-supported-devices: done
  docs-supported-functions: done
  docs-troubleshooting: done
  docs-use-cases: done
  dynamic-devices: done
  entity-category:
    status: exempt
    comment: Every entity is a primary value of a room or of the home (no configuration or diagnostic entities).
  entity-device-class: done
  entity-disabled-by-default:
    status: exempt
    comment: No entity is noisy or rarely useful; a home gets only the quantities its sensors measure.
  entity-translations: done
  exception-translations: done
  icon-translations: done
  reconfiguration-flow: done
  repair-issues: done
  stale-devices: done

  # Platinum
  async-dependency:
    status: exempt
    comment: The integration has no external library.
  inject-websession:
    status: exempt
    comment: The integration makes no HTTP requests of its own.
  strict-typing: done
