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
query:
  fields:
    config_entry_id:
      required: false
      selector:
        config_entry:
          integration: roomcanvas
    quantity:
      default: temperature
      selector:
        select:
          options: [temperature, humidity]
    start:
      selector:
        datetime:
    hours:
      selector:
        number:
          min: 0.1
          max: 87840
          step: 0.1
          unit_of_measurement: h
    end:
      selector:
        datetime:
    resolution:
      default: hour
      selector:
        select:
          options: ["5minute", hour, day, week, month]
    aggregate:
      default: mean
      selector:
        select:
          options: [mean, min, max]
    time_of_day_after:
      selector:
        time:
    time_of_day_before:
      selector:
        time:
    weekdays:
      selector:
        select:
          multiple: true
          options: ["0", "1", "2", "3", "4", "5", "6"]
    months:
      selector:
        select:
          multiple: true
          options: ["1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12"]
    years:
      selector:
        object:
    room:
      selector:
        text:
    above:
      selector:
        number:
          min: -50
          max: 100
          step: 0.1
          mode: box
    include_sources:
      default: false
      selector:
        boolean:
calibrate:
  fields:
    config_entry_id:
      required: true
      selector:
        config_entry:
          integration: roomcanvas
    duration:
      default: 60
      selector:
        number:
          min: 5
          max: 1440
          step: 5
          unit_of_measurement: min
    quantities:
      default: [temperature, humidity]
      selector:
        select:
          multiple: true
          options: [temperature, humidity, pressure]
    sensors:
      selector:
        text:
          multiple: true
cancel_calibration:
  fields:
    config_entry_id:
      required: true
      selector:
        config_entry:
          integration: roomcanvas
