# RoomCanvas example home: a 3-room flat on the 3rd floor of a 1900s block in Potsdam.
# Metres. Plan x runs along the facades (east-ish), plan y across the building (north-ish):
# y = 0 is the courtyard facade with the balcony, y = 8.6 the street facade.
# Room outlines run along wall centre lines; shared edges become interior walls.
# Edge n of a room runs from its vertex n to vertex n + 1 (counting from 0).
version: 1
name: Altbau flat, Brandenburger Vorstadt, Potsdam
location:
  latitude: 52.3972
  longitude: 13.0398
  elevation: 34
north_angle: 14.0
context:
  storeys_below: 3
  ground_margin: 12
walls:
  interior_thickness: 0.12
  exterior_thickness: 0.38
  railing_thickness: 0.06
  railing_height: 1.0
levels:
  - id: third-floor
    name: 3rd floor
    elevation: 9.45
    height: 2.75
    slab_thickness: 0.3

rooms:
  - id: hall
    name: Hall
    group: circulation
    area: Hallway
    # A corridor along the middle of the flat, widening into a foyer at the entrance.
    polygon: [[1.4, 4.4], [9.8, 4.4], [9.8, 6.8], [7.2, 6.8], [7.2, 5.6], [1.4, 5.6]]
  - id: living
    name: Living room
    group: living
    area: Living Room
    # L-shaped: the sitting area and a dining bay next to the kitchen.
    polygon: [[4.0, 0.0], [12.4, 0.0], [12.4, 3.2], [9.8, 3.2], [9.8, 4.4], [4.0, 4.4]]
  - id: kitchen
    name: Kitchen
    group: living
    area: Kitchen
    polygon: [[9.8, 3.2], [12.4, 3.2], [12.4, 8.6], [9.8, 8.6]]
  - id: bathroom
    name: Bathroom
    group: wet
    area: Bathroom
    polygon: [[3.6, 5.6], [6.0, 5.6], [6.0, 8.6], [3.6, 8.6]]
  - id: wc
    name: WC
    group: wet
    area: Toilet
    polygon: [[6.0, 5.6], [7.2, 5.6], [7.2, 8.6], [6.0, 8.6]]
  - id: bedroom
    name: Bedroom
    group: sleeping
    area: Bedroom
    polygon: [[0.0, 0.0], [4.0, 0.0], [4.0, 4.4], [0.0, 4.4]]
  - id: guest-room
    name: Guest room
    group: sleeping
    area: Guest Room
    # With a wardrobe niche reaching down beside the corridor.
    polygon: [[0.0, 4.4], [1.4, 4.4], [1.4, 5.6], [3.6, 5.6], [3.6, 8.6], [0.0, 8.6]]
  - id: balcony
    name: Balcony
    group: outdoor
    area: Balcony
    outdoor: true
    polygon: [[5.2, -1.6], [8.8, -1.6], [8.8, 0.0], [5.2, 0.0]]

openings:
  # Doors: drawn open by 90 degrees, hinged at the jamb nearer the edge's start, opening into
  # the room named in 'wall' unless 'opens_into' says otherwise.
  - {id: front-door, type: door, wall: {room: hall, edge: 2}, offset: 0.8, width: 1.0, height: 2.1}
  - {id: living-door, type: door, wall: {room: hall, edge: 0}, offset: 3.8, width: 1.0, opens_into: living}
  - {id: bedroom-door, type: door, wall: {room: bedroom, edge: 2}, offset: 0.7, width: 0.9}
  - {id: guest-room-door, type: door, wall: {room: guest-room, edge: 2}, offset: 0.7, width: 0.85}
  - {id: bathroom-door, type: door, wall: {room: bathroom, edge: 0}, offset: 0.35, width: 0.8}
  - {id: wc-door, type: door, wall: {room: wc, edge: 0}, offset: 0.2, width: 0.8}
  - {id: kitchen-door, type: door, wall: {room: hall, edge: 1}, offset: 0.2, width: 0.85, opens_into: kitchen}
  - {id: balcony-door, type: door, wall: {room: living, edge: 0}, offset: 3.6, width: 0.9, height: 2.25}
  # An open passage between the kitchen and the dining bay
  - {id: kitchen-passage, type: passage, wall: {room: living, edge: 2}, offset: 0.7, width: 1.4, height: 2.1}
  # Windows
  - {id: living-window, type: window, wall: {room: living, edge: 0}, offset: 1.7, width: 1.3, sill: 0.8, height: 1.6}
  - {id: dining-window, type: window, wall: {room: living, edge: 0}, offset: 6.4, width: 1.4, sill: 0.8, height: 1.6}
  - {id: kitchen-window, type: window, wall: {room: kitchen, edge: 2}, offset: 0.7, width: 1.2, sill: 0.95, height: 1.45}
  - {id: bedroom-window, type: window, wall: {room: bedroom, edge: 0}, offset: 1.4, width: 1.2, sill: 0.8, height: 1.6}
  - {id: bedroom-side-window, type: window, wall: {room: bedroom, edge: 3}, offset: 1.2, width: 0.9, sill: 0.9, height: 1.5}
  - {id: guest-room-window, type: window, wall: {room: guest-room, edge: 4}, offset: 1.2, width: 1.2, sill: 0.8, height: 1.6}
  - {id: guest-room-side-window, type: window, wall: {room: guest-room, edge: 5}, offset: 1.0, width: 0.9, sill: 0.9, height: 1.5}
  - {id: bathroom-window, type: window, wall: {room: bathroom, edge: 2}, offset: 0.8, width: 0.8, sill: 1.3, height: 1.0}
  - {id: wc-window, type: window, wall: {room: wc, edge: 2}, offset: 0.35, width: 0.5, sill: 1.5, height: 0.7}

sensors:
  # Positions: plan x, plan y, height above the floor (metres).
  - {id: hall, name: Hall, position: [7.6, 6.2, 1.5], quantities: [temperature, humidity]}
  - {id: living, name: Living room, position: [4.3, 2.5, 1.4], quantities: [temperature, humidity]}
  - {id: dining, name: Dining bay, position: [12.0, 1.5, 1.4], quantities: [temperature, humidity]}
  - id: kitchen
    name: Kitchen
    position: [10.2, 7.0, 1.5]
    quantities: [temperature, humidity, contact]
    opening: kitchen-window
  - {id: bathroom, name: Bathroom, position: [5.7, 6.2, 1.8], quantities: [temperature, humidity]}
  - {id: wc, name: WC, position: [6.6, 6.0, 1.6], quantities: [temperature, humidity]}
  - id: bedroom
    name: Bedroom
    position: [0.5, 1.0, 1.2]
    quantities: [temperature, humidity, contact]
    opening: bedroom-window
  - id: guest-room
    name: Guest room
    position: [3.2, 7.5, 1.3]
    quantities: [temperature, humidity, contact]
    opening: guest-room-window
  - id: balcony
    name: Balcony
    position: [8.4, -1.2, 1.2]
    quantities: [temperature, humidity, pressure]
    outdoor: true
