# Integration Quality Scale: every rule, with done, todo or exempt (and why).
rules:
  # Bronze
  action-setup:
    status: todo
    comment: Actions (configure_reporting, query) arrive with the integration and history work.
  appropriate-polling:
    status: exempt
    comment: Nothing is polled; every value is derived from state change events.
  brands:
    status: todo
    comment: Brand images are not submitted yet.
  common-modules: done
  config-flow: done
  config-flow-test-coverage: done
  dependency-transparency:
    status: exempt
    comment: The integration has no requirements; numpy and Pillow ship with Home Assistant.
  docs-actions:
    status: todo
    comment: No actions yet.
  docs-conditions:
    status: exempt
    comment: The integration provides no conditions.
  docs-high-level-description: done
  docs-installation-instructions: done
  docs-removal-instructions: done
  docs-triggers:
    status: exempt
    comment: The integration provides no triggers.
  entity-event-setup:
    status: todo
    comment: Room entities arrive with the integration work.
  entity-unique-id:
    status: todo
    comment: Room entities arrive with the integration work.
  has-entity-name:
    status: todo
    comment: Room entities arrive with the integration work.
  runtime-data: done
  test-before-configure: done
  test-before-setup: done
  unique-config-entry: done

  # Silver
  action-exceptions:
    status: todo
    comment: No actions yet.
  config-entry-unloading: done
  docs-configuration-parameters:
    status: todo
    comment: The options flow arrives with the integration work.
  docs-installation-parameters: done
  entity-unavailable:
    status: todo
    comment: Room entities arrive with the integration work.
  integration-owner: done
  log-when-unavailable:
    status: todo
    comment: Room entities arrive with the integration work.
  parallel-updates:
    status: todo
    comment: Entity platforms arrive with the integration work.
  reauthentication-flow:
    status: exempt
    comment: The integration connects to no service and holds no credentials.
  test-coverage: done

  # Gold
  devices:
    status: todo
    comment: A device per room arrives with the integration work.
  diagnostics:
    status: todo
    comment: Diagnostics arrive with the integration work.
  discovery:
    status: exempt
    comment: A home is a bundle of files made by the preprocessor; there is nothing on the network to discover.
  discovery-update-info:
    status: exempt
    comment: The integration is not discovered.
  docs-data-update:
    status: todo
    comment: Written with the room entities.
  docs-examples:
    status: todo
    comment: Automation examples are written with the room entities.
  docs-known-limitations:
    status: todo
    comment: Written with the integration work.
  docs-supported-devices:
    status: todo
    comment: Written with the sensor bindings.
  docs-supported-functions:
    status: todo
    comment: Written with the room entities.
  docs-troubleshooting:
    status: todo
    comment: Written with the integration work.
  docs-use-cases:
    status: todo
    comment: Written with the integration work.
  dynamic-devices:
    status: todo
    comment: Rooms of a rebuilt bundle arrive with the reconfigure flow.
  entity-category:
    status: todo
    comment: Room entities arrive with the integration work.
  entity-device-class:
    status: todo
    comment: Room entities arrive with the integration work.
  entity-disabled-by-default:
    status: todo
    comment: Room entities arrive with the integration work.
  entity-translations:
    status: todo
    comment: Room entities arrive with the integration work.
  exception-translations: done
  icon-translations:
    status: todo
    comment: Icons arrive with the room entities.
  reconfiguration-flow:
    status: todo
    comment: The reconfigure flow arrives with the integration work.
  repair-issues:
    status: todo
    comment: Repair issues arrive with the integration work.
  stale-devices:
    status: todo
    comment: Rooms removed from a rebuilt bundle arrive with the reconfigure flow.

  # Platinum
  async-dependency:
    status: exempt
    comment: The integration has no external library.
  inject-websession:
    status: exempt
    comment: The integration makes no HTTP requests of its own.
  strict-typing: done
