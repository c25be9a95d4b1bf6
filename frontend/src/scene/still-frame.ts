/**
 * The antialiased still frame. The card draws on demand: while the view moves every frame is
 * drawn straight to the canvas without antialiasing (the cheap path on weak GPUs); once it holds
 * still, one frame is drawn into a multisampled target (MSAA, WebGL2) and copied to the canvas,
 * so the picture the user looks at has smooth edges.
 *
 * The target takes the canvas's own encoding: three.js draws into render targets in its linear
 * working colour space, except into a target flagged as an XR target, which gets the canvas's
 * output colour space (sRGB) and tone mapping. So the still frame is drawn by the very programs
 * of the moving frames (nothing is compiled again), the volume view blends its sRGB image over
 * them as it does on the canvas, and 8 bits per channel are enough. The copy is one full-canvas
 * triangle that writes the texels as they are.
 */
import {
  BufferAttribute,
  BufferGeometry,
  type Camera,
  LinearFilter,
  Mesh,
  NearestFilter,
  OrthographicCamera,
  RawShaderMaterial,
  Scene,
  SRGBColorSpace,
  UnsignedByteType,
  WebGLRenderTarget,
  type WebGLRenderer,
} from 'three';

/** Samples per pixel of the still frame (clamped to what the context offers). */
export const STILL_SAMPLES = 4;

const COPY_VERTEX = /* glsl */ `
precision highp float;
attribute vec3 position;
varying vec2 vUv;
void main() {
  vUv = position.xy * 0.5 + 0.5;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
`;

const COPY_FRAGMENT = /* glsl */ `
precision highp float;
uniform sampler2D frame;
varying vec2 vUv;
void main() {
  gl_FragColor = texture2D(frame, vUv);
}
`;

/** A render target drawn in the canvas's encoding (see the module's comment). */
export class CanvasEncodedTarget extends WebGLRenderTarget {
  readonly isXRRenderTarget = true;
}

/** A target in the canvas's encoding: 8-bit sRGB bytes as they are, `samples` for MSAA. */
export function canvasEncodedTarget(
  width: number,
  height: number,
  samples: number,
  filter: typeof NearestFilter | typeof LinearFilter,
): CanvasEncodedTarget {
  const target = new CanvasEncodedTarget(width, height, {
    samples,
    type: UnsignedByteType,
    colorSpace: SRGBColorSpace,
    minFilter: filter,
    magFilter: filter,
    generateMipmaps: false,
    depthBuffer: true,
  });
  // Plain 8-bit storage of the sRGB bytes (not SRGB8_ALPHA8, which would encode twice).
  target.texture.internalFormat = 'RGBA8';
  return target;
}

/** Draws a target's texture over the whole canvas (its texels as they are, filtered). */
export class CanvasCopy {
  private readonly scene = new Scene();
  private readonly camera = new OrthographicCamera();
  private readonly material: RawShaderMaterial;
  private readonly geometry = new BufferGeometry();

  constructor(private readonly renderer: WebGLRenderer) {
    // One triangle over the whole canvas (three dimensions, as three.js bounds geometries).
    this.geometry.setAttribute(
      'position',
      new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3),
    );
    this.material = new RawShaderMaterial({
      name: 'still-frame-copy',
      vertexShader: COPY_VERTEX,
      fragmentShader: COPY_FRAGMENT,
      uniforms: { frame: { value: null } },
      depthTest: false,
      depthWrite: false,
    });
    const mesh = new Mesh(this.geometry, this.material);
    mesh.frustumCulled = false;
    this.scene.add(mesh);
  }

  /** Draws `scene` into `target`, then the target onto the canvas. */
  drawThrough(target: WebGLRenderTarget, scene: Scene, camera: Camera): void {
    const renderer = this.renderer;
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(previous);
    const uniform = this.material.uniforms.frame;
    if (uniform !== undefined) uniform.value = target.texture;
    // The copy draws no shadows: the map was drawn (if due) with the frame.
    renderer.render(this.scene, this.camera);
  }

  dispose(): void {
    this.material.dispose();
    this.geometry.dispose();
  }
}

export class StillFrame {
  private target: CanvasEncodedTarget | undefined;
  private readonly copy: CanvasCopy;
  private readonly samples: number;

  constructor(private readonly renderer: WebGLRenderer) {
    const gl = renderer.getContext();
    const max =
      typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext
        ? (gl.getParameter(gl.MAX_SAMPLES) as number)
        : 0;
    this.samples = Math.min(STILL_SAMPLES, max);
    this.copy = new CanvasCopy(renderer);
  }

  /** Whether the context can draw multisampled targets (WebGL2). */
  get available(): boolean {
    return this.samples > 0;
  }

  /** Samples per pixel of the still frame (0: none, the context has no multisampling). */
  get sampleCount(): number {
    return this.samples;
  }

  /**
   * Draws `scene` antialiased onto the canvas (the drawing buffer's size). Without multisampling
   * it draws the scene straight to the canvas, as a moving frame.
   */
  draw(scene: Scene, camera: Camera): void {
    const renderer = this.renderer;
    if (!this.available) {
      renderer.render(scene, camera);
      return;
    }
    const width = renderer.domElement.width;
    const height = renderer.domElement.height;
    let target = this.target;
    if (target === undefined) {
      target = canvasEncodedTarget(width, height, this.samples, NearestFilter);
      this.target = target;
    } else if (target.width !== width || target.height !== height) {
      target.setSize(width, height);
    }
    this.copy.drawThrough(target, scene, camera);
  }

  dispose(): void {
    this.target?.dispose();
    this.target = undefined;
    this.copy.dispose();
  }
}
