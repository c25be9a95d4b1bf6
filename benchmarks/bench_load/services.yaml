watch:
  fields:
    entities:
      required: true
      selector:
        entity:
          multiple: true
burst:
  fields:
    sources:
      required: true
      selector:
        object:
    rate:
      required: true
      selector:
        number:
          min: 1
          max: 100000
    seconds:
      required: true
      selector:
        number:
          min: 0.1
          max: 3600
    grace:
      selector:
        number:
          min: 0
          max: 60
report:
