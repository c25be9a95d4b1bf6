
import{C as e,D as t,E as n,H as r,M as i,N as a,O as o,R as s,S as c,T as l,U as u,V as d,_ as f,b as p,g as m,k as h,v as g,w as _,x as v,y}from"./roomcanvas-card-ullxNm7V.js";function b(e){let t={type:`roomcanvas/series`,entry_id:e.entry,start:new Date(e.range.start*1e3).toISOString(),end:new Date(e.range.end*1e3).toISOString(),resolution:e.resolution,aggregate:e.aggregate,quantities:[e.quantity]};return e.threshold!==void 0&&(t.threshold={value:e.threshold.value,quantity:e.quantity,direction:e.threshold.below?`below`:`above`}),t}function x(e){return JSON.stringify([e.entry,e.quantity,e.range.start,e.range.end,e.resolution,e.aggregate,e.threshold?.value??null,e.threshold?.below??null])}function S(e,t){let n=e?.code,r=e?.message,i=a(t);switch(n){case`too_many_points`:return i(`card.time.error.too_many_points`);case`recorder_not_loaded`:return i(`card.time.error.no_recorder`);case`unknown_command`:return i(`card.time.error.no_history`);case`invalid_request`:return i(`card.time.error.refused`,{message:typeof r==`string`?r:i(`card.time.error.refused_invalid`)});case`not_found`:case`no_entry`:return i(`card.time.error.not_found`)}return typeof r==`string`&&r!==``?i(`card.time.error.failed_because`,{message:r}):e instanceof Error?i(`card.time.error.failed_because`,{message:e.message}):i(`card.time.error.failed`)}var C=class{constructor(e=48){this.capacity=e,this.entries=new Map}get size(){return this.entries.size}has(e){return this.entries.has(x(e))}fetch(e,t){let n=x(t),r=this.entries.get(n);if(r!==void 0)return this.entries.delete(n),this.entries.set(n,r),r;let i=e.callWS(b(t));for(this.entries.set(n,i),i.catch(()=>{this.entries.get(n)===i&&this.entries.delete(n)});this.entries.size>this.capacity;){let e=this.entries.keys().next().value;if(e===void 0)break;this.entries.delete(e)}return i}clear(){this.entries.clear()}},w=.5,T=class{constructor(e,t=Date.now){this.host=e,this.mode=`live`,this.preset=`24h`,this.range={start:0,end:1},this.resolution=`hour`,this.autoResolution=!0,this.aggregate=`mean`,this.time=0,this.playing=!1,this.speed=2,this.loop=!0,this.threshold={enabled:!1,value:24,below:!1},this.thresholdSet=!1,this.error=null,this.series={},this.steps=[],this.quantity=`temperature`,this.cache=new C,this.chunks=[],this.loaded=new Map,this.pending=new Set,this.generation=0,this.tick=e=>{if(this.frame=void 0,!this.playing)return;let t=this.lastFrameMs===void 0?0:Math.min(.25,(e-this.lastFrameMs)/1e3);this.lastFrameMs=e;let n=this.time+t*this.speed*v[this.resolution],r=this.latestTime();if(n>=r){if(this.loop)n=this.range.start;else{n=r,this.time=n,this.pause(),this.host.timeChanged();return}}this.time=n,this.ensureData(),this.host.timeChanged(),this.host.stateChanged(),this.host.canAnimate()&&(this.frame=requestAnimationFrame(this.tick))},this.now=t}hostConnected(){}hostDisconnected(){this.pause()}get loading(){return this.pending.size>0}get requestsCached(){return this.cache.size}configure(e){this.speed=e.speed,this.mode===`live`&&(this.preset=e.history_range);let t=`${e.threshold??``}|${e.threshold_direction}`;t!==this.configThreshold&&(this.configThreshold=t,this.thresholdSet=e.threshold!==void 0,this.threshold={enabled:e.threshold!==void 0,value:e.threshold??this.threshold.value,below:e.threshold_direction===`below`},this.mode===`history`&&this.reload()),!e.time_bar&&this.mode===`history`&&this.setMode(`live`)}setContext(e,t,n,r){this.hass=e;let i=t!==this.entry||n!==this.quantity;this.entry=t,this.quantity=n;let a=!1;if(r!==void 0&&!this.thresholdSet){let e=s(n,r);a=e!==this.threshold.value,this.threshold={...this.threshold,value:e}}(i||a&&this.threshold.enabled)&&this.mode===`history`&&this.reload()}values(){if(this.mode===`history`&&this.roles!==void 0)return l(this.series,this.roles,this.quantity,this.time)}shownTimeMs(){return this.mode===`history`?this.time*1e3:this.now()}setMode(e){e!==this.mode&&(this.pause(),this.mode=e,e===`history`?(this.preset!==`custom`&&(this.range=t(this.preset,this.now()/1e3)),this.time=this.latestTime(),this.reload()):(this.generation+=1,this.pending.clear(),this.error=null),this.host.timeChanged(),this.host.stateChanged())}setPreset(e){this.preset=e,e===`custom`?this.host.stateChanged():this.setRange(t(e,this.now()/1e3))}setRange(e){e.end>e.start?(this.range={...e},this.time=Math.min(Math.max(this.time,e.start),this.latestTime()),this.reload(),this.host.timeChanged(),this.host.stateChanged()):(this.error=i(this.hass,`card.time.error.range_order`),this.host.stateChanged())}setResolution(e){this.autoResolution=e===`auto`,e!==`auto`&&(this.resolution=e),this.reload(),this.host.timeChanged(),this.host.stateChanged()}setAggregate(e){this.aggregate=e,this.reload(),this.host.timeChanged(),this.host.stateChanged()}setThreshold(e){e.value!==void 0&&(this.thresholdSet=!0),this.threshold={...this.threshold,...e},this.reload(),this.host.timeChanged(),this.host.stateChanged()}setSpeed(e){this.speed=e,this.host.stateChanged()}setLoop(e){this.loop=e,this.host.stateChanged()}setTime(e){this.time=Math.min(Math.max(e,this.range.start),this.range.end),this.ensureData(),this.host.timeChanged(),this.host.stateChanged()}play(){this.mode!==`history`||this.playing||(this.time>=this.latestTime()-1&&(this.time=this.range.start),this.playing=!0,this.lastFrameMs=void 0,this.wake(),this.host.stateChanged())}pause(){this.playing&&(this.playing=!1,this.frame!==void 0&&cancelAnimationFrame(this.frame),this.frame=void 0,this.host.stateChanged())}wake(){this.playing&&this.frame===void 0&&this.host.canAnimate()&&(this.lastFrameMs=void 0,this.frame=requestAnimationFrame(this.tick))}dispose(){this.pause(),this.generation+=1,this.pending.clear()}latestTime(){return Math.min(this.range.end,this.now()/1e3-60)}reload(){this.generation+=1,this.loaded.clear(),this.pending.clear(),this.series={},this.roles=void 0,this.steps=[],this.shares=void 0,this.error=null,this.autoResolution&&(this.resolution=_(this.range)),this.chunks=this.threshold.enabled?[{...this.range}]:e(this.range,this.resolution),this.ensureData()}ensureData(){if(this.mode!==`history`||this.chunks.length===0)return;let e=c(this.chunks,this.time),t=[e],n=this.chunks[e];if(this.playing&&n!==void 0&&(this.time-n.start)/(n.end-n.start)>=w){let n=e+1<this.chunks.length?e+1:this.loop?0:-1;n>=0&&t.push(n)}for(let e of t)this.fetchChunk(e)}query(e){if(this.entry!==void 0)return{entry:this.entry,quantity:this.quantity,range:e,resolution:this.resolution,aggregate:this.aggregate,...this.threshold.enabled?{threshold:{value:this.threshold.value,below:this.threshold.below}}:{}}}fetchChunk(e){let t=this.hass,r=this.chunks[e];if(t===void 0||r===void 0||this.loaded.has(e)||this.pending.has(e))return;let i=this.query(r);if(i===void 0)return;let a=this.generation;this.pending.add(e),this.cache.fetch(t,i).then(t=>{a===this.generation&&(this.pending.delete(e),this.loaded.set(e,t),this.series=n([...this.loaded.values()]),this.roles=t.entities,this.steps=o(this.series),t.shares!==void 0&&(this.shares=t.shares),this.host.timeChanged(),this.host.stateChanged())},t=>{a===this.generation&&(this.pending.delete(e),this.error=S(t,this.hass),this.host.stateChanged())}),this.host.stateChanged()}};function E(e,t){return r`
    <select
      class="range"
      aria-label=${t(`card.time.range`)}
      @change=${t=>{e.setPreset(t.target.value)}}
    >
      ${[...y,`custom`].map(n=>r`<option value=${n} ?selected=${n===e.preset}>
            ${t(n===`custom`?`card.time.custom`:`choice.history_range.${n}`)}
          </option>`)}
    </select>
    <select
      class="resolution"
      aria-label=${t(`card.time.interval`)}
      @change=${t=>{e.setResolution(t.target.value)}}
    >
      <option value="auto" ?selected=${e.autoResolution}>
        ${t(`card.time.auto.${e.resolution}`)}
      </option>
      ${p.map(n=>r`<option value=${n} ?selected=${!e.autoResolution&&n===e.resolution}>
            ${t(`card.time.resolution.${n}`)}
          </option>`)}
    </select>
    <select
      class="aggregate"
      aria-label=${t(`card.time.aggregate`)}
      @change=${t=>{e.setAggregate(t.target.value)}}
    >
      ${g.map(n=>r`<option value=${n} ?selected=${n===e.aggregate}>
            ${t(`card.time.aggregates.${n}`)}
          </option>`)}
    </select>
  `}function D(e,t,n,i,a){return r`
    ${t.preset===`custom`?O(e,t,i,a):d}
    ${k(t,n,a)} ${A(e,t,a)}
    ${t.error===null?d:r`<p class="error" role="status">${t.error}</p>`}
  `}function O(e,t,n,i){let a=()=>{let r=e.renderRoot,i=r.querySelector(`input.start`)?.value??``,a=r.querySelector(`input.end`)?.value??``,o=m(i,n),s=m(a,n);o!==null&&s!==null&&t.setRange({start:o,end:s})};return r`<div class="row custom">
    <label
      >${i(`card.time.from`)}
      <input
        class="start"
        type="datetime-local"
        .value=${f(t.range.start,n)}
        @change=${a}
    /></label>
    <label
      >${i(`card.time.to`)}
      <input
        class="end"
        type="datetime-local"
        .value=${f(t.range.end,n)}
        @change=${a}
    /></label>
  </div>`}function k(e,t,n){let i=e.playing,a=n(i?`card.time.pause`:`card.time.play`);return r`<div class="row playback">
      <button
        type="button"
        class="play"
        aria-label=${a}
        title=${a}
        @click=${()=>{i?e.pause():e.play()}}
      >
        <svg viewBox="0 0 24 24" aria-hidden="true">
          <path d=${i?`M6 5h4v14H6zm8 0h4v14h-4z`:`M8 5v14l11-7z`} fill="currentColor" />
        </svg>
      </button>
      <input
        class="slider"
        type="range"
        aria-label=${n(`card.time.shown_time`)}
        min=${e.range.start}
        max=${e.range.end}
        step=${v[e.resolution]>=86400?3600:300}
        .value=${String(e.time)}
        @input=${t=>{e.setTime(Number(t.target.value))}}
      />
      <select
        class="speed"
        aria-label=${n(`card.time.speed`)}
        @change=${t=>{e.setSpeed(Number(t.target.value))}}
      >
        ${[...new Set([...h,e.speed])].sort((e,t)=>e-t).map(t=>r`<option value=${t} ?selected=${t===e.speed}>${t}×</option>`)}
      </select>
      <label class="loop" title=${n(`card.time.loop`)}
        ><input
          type="checkbox"
          .checked=${e.loop}
          @change=${t=>{e.setLoop(t.target.checked)}}
        />${n(`card.time.loop`)}</label
      >
    </div>
    <div class="row">
      <span class="time shown-time" aria-live="off">${t}</span>
      ${e.error===null&&e.loading?r`<span class="note" role="status">${n(`card.time.loading`)}</span>`:d}
    </div>`}function A(e,t,n){let i=t.threshold;return r`<div class="row threshold">
    <label
      ><input
        class="threshold-toggle"
        type="checkbox"
        .checked=${i.enabled}
        @change=${e=>{t.setThreshold({enabled:e.target.checked})}}
      />${n(`card.time.threshold_toggle`)}</label
    >
    <select
      class="direction"
      aria-label=${n(`card.time.direction`)}
      @change=${e=>{t.setThreshold({below:e.target.value===`below`})}}
    >
      <option value="above" ?selected=${!i.below}>${n(`card.time.above`)}</option>
      <option value="below" ?selected=${i.below}>${n(`card.time.below`)}</option>
    </select>
    <input
      class="threshold-value"
      type="number"
      step="0.5"
      aria-label=${n(`card.time.threshold`)}
      .value=${String(i.value)}
      @change=${e=>{let n=Number(e.target.value);Number.isFinite(n)&&t.setThreshold({value:n})}}
    />
    <span>${e.unit}</span>
  </div>`}var j=u`
  select,
  input[type='number'],
  input[type='datetime-local'] {
    box-sizing: border-box;
    font: inherit;
    height: 32px;
    max-width: 100%;
    color: var(--primary-text-color, #212121);
    background: var(--card-background-color, var(--ha-card-background, #fff));
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    border-radius: 4px;
  }
  input[type='number'] {
    width: 4.5em;
  }
  .play {
    width: 36px;
    height: 36px;
    padding: 6px;
    border: none;
    border-radius: 50%;
    color: var(--text-primary-color, #fff);
    background: var(--primary-color, #03a9f4);
    cursor: pointer;
    flex: none;
  }
  .play svg {
    width: 24px;
    height: 24px;
    display: block;
  }
  .slider {
    flex: 1 1 140px;
    min-width: 120px;
    accent-color: var(--primary-color, #03a9f4);
  }
  .shown-time {
    color: var(--primary-text-color, #212121);
    font-weight: 500;
    line-height: 20px;
  }
  label {
    display: inline-flex;
    align-items: center;
    gap: 4px;
  }
  .error {
    margin: 4px 0 0;
    color: var(--error-color, #db4437);
  }
  .note {
    color: var(--secondary-text-color, #727272);
  }
`;export{T as TimeController,j as historyBarStyles,E as renderHistoryChoices,D as renderHistoryRows};