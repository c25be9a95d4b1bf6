/** The sensors as small spheres at their positions, each in its value's colour (grey: none). */
import {
  Color,
  InstancedMesh,
  type Material,
  Matrix4,
  type Object3D,
  SphereGeometry,
  SRGBColorSpace,
} from 'three';

import type { Rgb } from '../colour-scale.js';
import type { BundleSensor } from '../home.js';

const SENSOR_GREY: Rgb = [0.62, 0.62, 0.62];

export class SensorMarkers {
  private readonly ids: string[] = [];
  private readonly markers: InstancedMesh;

  constructor(
    sensors: readonly BundleSensor[],
    material: Material,
    private readonly parent: Object3D,
  ) {
    const markers = new InstancedMesh(new SphereGeometry(0.12, 16, 10), material, sensors.length);
    const matrix = new Matrix4();
    sensors.forEach((sensor, i) => {
      matrix.makeTranslation(sensor.position[0], sensor.position[1], sensor.position[2]);
      markers.setMatrixAt(i, matrix);
      markers.setColorAt(i, new Color().setRGB(...SENSOR_GREY, SRGBColorSpace));
      this.ids.push(sensor.sensor);
    });
    markers.name = 'sensors';
    markers.castShadow = false;
    this.markers = markers;
    parent.add(markers);
  }

  /** Colours the markers (null or missing: grey). Returns whether any changed. */
  update(colours: Readonly<Record<string, Rgb | null>>): boolean {
    let changed = false;
    const colour = new Color();
    const current = new Color();
    const markers = this.markers;
    for (const [i, id] of this.ids.entries()) {
      colour.setRGB(...(colours[id] ?? SENSOR_GREY), SRGBColorSpace);
      markers.getColorAt(i, current);
      if (!current.equals(colour)) {
        markers.setColorAt(i, colour);
        changed = true;
      }
    }
    if (!changed || markers.instanceColor === null) return false;
    markers.instanceColor.needsUpdate = true;
    return true;
  }

  dispose(): void {
    this.parent.remove(this.markers);
    this.markers.geometry.dispose();
    this.markers.dispose();
  }
}
