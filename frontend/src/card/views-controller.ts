/**
 * The card's camera views: the config's and those saved in this browser for the shown entry,
 * flying to one, saving the current pose, copying a view as YAML (or showing the YAML where the
 * clipboard refuses), and the short notice that says what happened. A Lit controller: the host
 * renders the view bar from it and is updated when it changes.
 */
import type { ReactiveController, ReactiveControllerHost, TemplateResult } from 'lit';

import { renderViewBar, renderYamlPanel, type ViewBarHandlers } from '../camera-view-bar.js';
import { ViewStore, viewYaml, type CameraView } from '../camera-views.js';
import type { Translate } from '../localize/localize.js';
import type { HomeScene } from '../scene/home-scene.js';

/** How long a notice shows (ms). */
const NOTICE_MS = 2500;

export interface ViewsTarget {
  scene(): Pick<HomeScene, 'cameraPose' | 'setView'> | undefined;
  /** The config's views. */
  configured(): readonly CameraView[];
  /** The camera is about to move. */
  moving(): void;
  requestRender(): void;
  /** The texts in the user's language. */
  t: Translate;
}

export class ViewsController implements ReactiveController {
  private saved: CameraView[] = [];
  private notice: string | undefined;
  private yamlText: string | undefined;
  private store: ViewStore | undefined;
  private noticeTimer: number | undefined;

  constructor(
    private readonly host: ReactiveControllerHost,
    private readonly target: ViewsTarget,
  ) {
    host.addController(this);
  }

  hostDisconnected(): void {
    clearTimeout(this.noticeTimer);
    this.notice = undefined;
  }

  /** Opens the views saved in this browser for a home's entry. */
  open(entryId: string): void {
    this.store = new ViewStore(browserStorage(), entryId);
    this.saved = this.store.list();
    this.host.requestUpdate();
  }

  /** Forgets the entry's views (the scene is torn down). */
  close(): void {
    this.store = undefined;
    this.yamlText = undefined;
  }

  /** The view chips, and the YAML panel when one is open. */
  render(): TemplateResult[] {
    const t = this.target.t;
    const bar = renderViewBar(this.target.configured(), this.saved, this.notice, this.handlers, t);
    if (this.yamlText === undefined) return [bar];
    return [
      bar,
      renderYamlPanel(
        this.yamlText,
        () => {
          this.setYaml(undefined);
        },
        t,
      ),
    ];
  }

  private readonly handlers: ViewBarHandlers = {
    select: (view) => {
      this.target.moving();
      if (this.target.scene()?.setView(view, true)) this.target.requestRender();
    },
    save: () => {
      const pose = this.target.scene()?.cameraPose;
      if (pose === undefined || this.store === undefined) return;
      const taken = this.target.configured().map((view) => view.name);
      const view = this.store.save(pose.position, pose.target, taken);
      this.saved = this.store.list();
      const t = this.target.t;
      this.showNotice(
        view === undefined ? t('card.views.not_kept') : t('card.views.saved', { name: view.name }),
      );
    },
    copy: (view) => {
      const yaml = viewYaml(view);
      const clipboard = (navigator as Partial<Navigator>).clipboard;
      if (clipboard === undefined) {
        this.setYaml(yaml);
        return;
      }
      clipboard.writeText(yaml).then(
        () => {
          this.showNotice(this.target.t('card.views.copied', { name: view.name }));
        },
        () => {
          this.setYaml(yaml);
        },
      );
    },
    remove: (view) => {
      this.store?.remove(view.name);
      this.saved = this.store?.list() ?? [];
      this.host.requestUpdate();
    },
  };

  private setYaml(text: string | undefined): void {
    this.yamlText = text;
    this.host.requestUpdate();
  }

  private showNotice(text: string): void {
    this.notice = text;
    this.host.requestUpdate();
    clearTimeout(this.noticeTimer);
    this.noticeTimer = window.setTimeout(() => {
      this.notice = undefined;
      this.host.requestUpdate();
    }, NOTICE_MS);
  }
}

/** The page's localStorage, or none where the browser refuses it (sandboxed frames). */
function browserStorage(): Storage | undefined {
  try {
    return window.localStorage;
  } catch {
    return undefined;
  }
}
