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
class CanvasEncodedTarget extends WebGLRenderTarget {
  readonly isXRRenderTarget = true;
}

export class StillFrame {
  private target: CanvasEncodedTarget | undefined;
  private readonly copyScene = new Scene();
  private readonly copyCamera = new OrthographicCamera();
  private readonly copyMaterial: RawShaderMaterial;
  private readonly copyGeometry = new BufferGeometry();
  private readonly samples: number;

  constructor(private readonly renderer: WebGLRenderer) {
    const gl = renderer.getContext();
    const max =
      typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext
        ? (gl.getParameter(gl.MAX_SAMPLES) as number)
        : 0;
    this.samples = Math.min(STILL_SAMPLES, max);
    // One triangle over the whole canvas (three dimensions, as three.js bounds geometries).
    this.copyGeometry.setAttribute(
      'position',
      new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3),
    );
    this.copyMaterial = new RawShaderMaterial({
      name: 'still-frame-copy',
      vertexShader: COPY_VERTEX,
      fragmentShader: COPY_FRAGMENT,
      uniforms: { frame: { value: null } },
      depthTest: false,
      depthWrite: false,
    });
    const mesh = new Mesh(this.copyGeometry, this.copyMaterial);
    mesh.frustumCulled = false;
    this.copyScene.add(mesh);
  }

  /** Whether the context can draw multisampled targets (WebGL2). */
  get available(): boolean {
    return this.samples > 0;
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
      target = new CanvasEncodedTarget(width, height, {
        samples: this.samples,
        type: UnsignedByteType,
        colorSpace: SRGBColorSpace,
        minFilter: NearestFilter,
        magFilter: NearestFilter,
        generateMipmaps: false,
        depthBuffer: true,
      });
      // Plain 8-bit storage of the sRGB bytes (not SRGB8_ALPHA8, which would encode twice).
      target.texture.internalFormat = 'RGBA8';
      this.target = target;
    } else if (target.width !== width || target.height !== height) {
      target.setSize(width, height);
    }
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(previous);
    const uniform = this.copyMaterial.uniforms.frame;
    if (uniform !== undefined) uniform.value = target.texture;
    // The copy draws no shadows: the map was drawn (if due) with the frame.
    renderer.render(this.copyScene, this.copyCamera);
  }

  dispose(): void {
    this.target?.dispose();
    this.target = undefined;
    this.copyMaterial.dispose();
    this.copyGeometry.dispose();
  }
}
