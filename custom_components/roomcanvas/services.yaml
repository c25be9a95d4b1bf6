configure_reporting:
  fields:
    config_entry_id:
      required: false
      selector:
        config_entry:
          integration: roomcanvas
    min_interval:
      default: 10
      selector:
        number:
          min: 0
          max: 3600
          unit_of_measurement: s
    max_interval:
      default: 900
      selector:
        number:
          min: 1
          max: 65534
          unit_of_measurement: s
    temperature_change:
      default: 0.1
      selector:
        number:
          min: 0.01
          max: 10
          step: 0.01
          unit_of_measurement: "°C"
    humidity_change:
      default: 1
      selector:
        number:
          min: 0.01
          max: 50
          step: 0.01
          unit_of_measurement: "%"
    pressure_change:
      default: 1
      selector:
        number:
          min: 1
          max: 100
          unit_of_measurement: hPa
