/*! Includes Lit, Copyright 2017 Google LLC, BSD-3-Clause */
var e=globalThis,t=e.ShadowRoot&&(e.ShadyCSS===void 0||e.ShadyCSS.nativeShadow)&&`adoptedStyleSheets`in Document.prototype&&`replace`in CSSStyleSheet.prototype,n=Symbol(),r=new WeakMap,i=class{constructor(e,t,r){if(this._$cssResult$=!0,r!==n)throw Error("CSSResult is not constructable. Use `unsafeCSS` or `css` instead.");this.cssText=e,this.t=t}get styleSheet(){let e=this.o,n=this.t;if(t&&e===void 0){let t=n!==void 0&&n.length===1;t&&(e=r.get(n)),e===void 0&&((this.o=e=new CSSStyleSheet).replaceSync(this.cssText),t&&r.set(n,e))}return e}toString(){return this.cssText}},a=e=>new i(typeof e==`string`?e:e+``,void 0,n),o=(e,...t)=>new i(e.length===1?e[0]:t.reduce((t,n,r)=>t+(e=>{if(!0===e._$cssResult$)return e.cssText;if(typeof e==`number`)return e;throw Error(`Value passed to 'css' function must be a 'css' function result: `+e+`. Use 'unsafeCSS' to pass non-literal values, but take care to ensure page security.`)})(n)+e[r+1],e[0]),e,n),s=(n,r)=>{if(t)n.adoptedStyleSheets=r.map(e=>e instanceof CSSStyleSheet?e:e.styleSheet);else for(let t of r){let r=document.createElement(`style`),i=e.litNonce;i!==void 0&&r.setAttribute(`nonce`,i),r.textContent=t.cssText,n.appendChild(r)}},c=t?e=>e:e=>e instanceof CSSStyleSheet?(e=>{let t=``;for(let n of e.cssRules)t+=n.cssText;return a(t)})(e):e,{is:l,defineProperty:u,getOwnPropertyDescriptor:d,getOwnPropertyNames:f,getOwnPropertySymbols:p,getPrototypeOf:m}=Object,h=globalThis,g=h.trustedTypes,_=g?g.emptyScript:``,v=h.reactiveElementPolyfillSupport,y=(e,t)=>e,b={toAttribute(e,t){switch(t){case Boolean:e=e?_:null;break;case Object:case Array:e=e==null?e:JSON.stringify(e)}return e},fromAttribute(e,t){let n=e;switch(t){case Boolean:n=e!==null;break;case Number:n=e===null?null:Number(e);break;case Object:case Array:try{n=JSON.parse(e)}catch{n=null}}return n}},ee=(e,t)=>!l(e,t),te={attribute:!0,type:String,converter:b,reflect:!1,useDefault:!1,hasChanged:ee};Symbol.metadata??=Symbol(`metadata`),h.litPropertyMetadata??=new WeakMap;var x=class extends HTMLElement{static addInitializer(e){this._$Ei(),(this.l??=[]).push(e)}static get observedAttributes(){return this.finalize(),this._$Eh&&[...this._$Eh.keys()]}static createProperty(e,t=te){if(t.state&&(t.attribute=!1),this._$Ei(),this.prototype.hasOwnProperty(e)&&((t=Object.create(t)).wrapped=!0),this.elementProperties.set(e,t),!t.noAccessor){let n=Symbol(),r=this.getPropertyDescriptor(e,n,t);r!==void 0&&u(this.prototype,e,r)}}static getPropertyDescriptor(e,t,n){let{get:r,set:i}=d(this.prototype,e)??{get(){return this[t]},set(e){this[t]=e}};return{get:r,set(t){let a=r?.call(this);i?.call(this,t),this.requestUpdate(e,a,n)},configurable:!0,enumerable:!0}}static getPropertyOptions(e){return this.elementProperties.get(e)??te}static _$Ei(){if(this.hasOwnProperty(y(`elementProperties`)))return;let e=m(this);e.finalize(),e.l!==void 0&&(this.l=[...e.l]),this.elementProperties=new Map(e.elementProperties)}static finalize(){if(this.hasOwnProperty(y(`finalized`)))return;if(this.finalized=!0,this._$Ei(),this.hasOwnProperty(y(`properties`))){let e=this.properties,t=[...f(e),...p(e)];for(let n of t)this.createProperty(n,e[n])}let e=this[Symbol.metadata];if(e!==null){let t=litPropertyMetadata.get(e);if(t!==void 0)for(let[e,n]of t)this.elementProperties.set(e,n)}this._$Eh=new Map;for(let[e,t]of this.elementProperties){let n=this._$Eu(e,t);n!==void 0&&this._$Eh.set(n,e)}this.elementStyles=this.finalizeStyles(this.styles)}static finalizeStyles(e){let t=[];if(Array.isArray(e)){let n=new Set(e.flat(1/0).reverse());for(let e of n)t.unshift(c(e))}else e!==void 0&&t.push(c(e));return t}static _$Eu(e,t){let n=t.attribute;return!1===n?void 0:typeof n==`string`?n:typeof e==`string`?e.toLowerCase():void 0}constructor(){super(),this._$Ep=void 0,this.isUpdatePending=!1,this.hasUpdated=!1,this._$Em=null,this._$Ev()}_$Ev(){this._$ES=new Promise(e=>this.enableUpdating=e),this._$AL=new Map,this._$E_(),this.requestUpdate(),this.constructor.l?.forEach(e=>e(this))}addController(e){(this._$EO??=new Set).add(e),this.renderRoot!==void 0&&this.isConnected&&e.hostConnected?.()}removeController(e){this._$EO?.delete(e)}_$E_(){let e=new Map,t=this.constructor.elementProperties;for(let n of t.keys())this.hasOwnProperty(n)&&(e.set(n,this[n]),delete this[n]);e.size>0&&(this._$Ep=e)}createRenderRoot(){let e=this.shadowRoot??this.attachShadow(this.constructor.shadowRootOptions);return s(e,this.constructor.elementStyles),e}connectedCallback(){this.renderRoot??=this.createRenderRoot(),this.enableUpdating(!0),this._$EO?.forEach(e=>e.hostConnected?.())}enableUpdating(e){}disconnectedCallback(){this._$EO?.forEach(e=>e.hostDisconnected?.())}attributeChangedCallback(e,t,n){this._$AK(e,n)}_$ET(e,t){let n=this.constructor.elementProperties.get(e),r=this.constructor._$Eu(e,n);if(r!==void 0&&!0===n.reflect){let i=(n.converter?.toAttribute===void 0?b:n.converter).toAttribute(t,n.type);this._$Em=e,i==null?this.removeAttribute(r):this.setAttribute(r,i),this._$Em=null}}_$AK(e,t){let n=this.constructor,r=n._$Eh.get(e);if(r!==void 0&&this._$Em!==r){let e=n.getPropertyOptions(r),i=typeof e.converter==`function`?{fromAttribute:e.converter}:e.converter?.fromAttribute===void 0?b:e.converter;this._$Em=r;let a=i.fromAttribute(t,e.type);this[r]=a??this._$Ej?.get(r)??a,this._$Em=null}}requestUpdate(e,t,n,r=!1,i){if(e!==void 0){let a=this.constructor;if(!1===r&&(i=this[e]),n??=a.getPropertyOptions(e),!((n.hasChanged??ee)(i,t)||n.useDefault&&n.reflect&&i===this._$Ej?.get(e)&&!this.hasAttribute(a._$Eu(e,n))))return;this.C(e,t,n)}!1===this.isUpdatePending&&(this._$ES=this._$EP())}C(e,t,{useDefault:n,reflect:r,wrapped:i},a){n&&!(this._$Ej??=new Map).has(e)&&(this._$Ej.set(e,a??t??this[e]),!0!==i||a!==void 0)||(this._$AL.has(e)||(this.hasUpdated||n||(t=void 0),this._$AL.set(e,t)),!0===r&&this._$Em!==e&&(this._$Eq??=new Set).add(e))}async _$EP(){this.isUpdatePending=!0;try{await this._$ES}catch(e){Promise.reject(e)}let e=this.scheduleUpdate();return e!=null&&await e,!this.isUpdatePending}scheduleUpdate(){return this.performUpdate()}performUpdate(){if(!this.isUpdatePending)return;if(!this.hasUpdated){if(this.renderRoot??=this.createRenderRoot(),this._$Ep){for(let[e,t]of this._$Ep)this[e]=t;this._$Ep=void 0}let e=this.constructor.elementProperties;if(e.size>0)for(let[t,n]of e){let{wrapped:e}=n,r=this[t];!0!==e||this._$AL.has(t)||r===void 0||this.C(t,void 0,n,r)}}let e=!1,t=this._$AL;try{e=this.shouldUpdate(t),e?(this.willUpdate(t),this._$EO?.forEach(e=>e.hostUpdate?.()),this.update(t)):this._$EM()}catch(t){throw e=!1,this._$EM(),t}e&&this._$AE(t)}willUpdate(e){}_$AE(e){this._$EO?.forEach(e=>e.hostUpdated?.()),this.hasUpdated||(this.hasUpdated=!0,this.firstUpdated(e)),this.updated(e)}_$EM(){this._$AL=new Map,this.isUpdatePending=!1}get updateComplete(){return this.getUpdateComplete()}getUpdateComplete(){return this._$ES}shouldUpdate(e){return!0}update(e){this._$Eq&&=this._$Eq.forEach(e=>this._$ET(e,this[e])),this._$EM()}updated(e){}firstUpdated(e){}};x.elementStyles=[],x.shadowRootOptions={mode:`open`},x[y(`elementProperties`)]=new Map,x[y(`finalized`)]=new Map,v?.({ReactiveElement:x}),(h.reactiveElementVersions??=[]).push(`2.1.2`);var ne=globalThis,re=e=>e,S=ne.trustedTypes,ie=S?S.createPolicy(`lit-html`,{createHTML:e=>e}):void 0,ae=`$lit$`,C=`lit$${Math.random().toFixed(9).slice(2)}$`,oe=`?`+C,se=`<${oe}>`,w=document,T=()=>w.createComment(``),E=e=>e===null||typeof e!=`object`&&typeof e!=`function`,ce=Array.isArray,le=e=>ce(e)||typeof e?.[Symbol.iterator]==`function`,ue=`[ 	
\f\r]`,D=/<(?:(!--|\/[^a-zA-Z])|(\/?[a-zA-Z][^>\s]*)|(\/?$))/g,de=/-->/g,fe=/>/g,O=RegExp(`>|${ue}(?:([^\\s"'>=/]+)(${ue}*=${ue}*(?:[^ \t\n\f\r"'\`<>=]|("|')|))|$)`,`g`),pe=/'/g,me=/"/g,he=/^(?:script|style|textarea|title)$/i,k=(e=>(t,...n)=>({_$litType$:e,strings:t,values:n}))(1),A=Symbol.for(`lit-noChange`),j=Symbol.for(`lit-nothing`),ge=new WeakMap,M=w.createTreeWalker(w,129);function _e(e,t){if(!ce(e)||!e.hasOwnProperty(`raw`))throw Error(`invalid template strings array`);return ie===void 0?t:ie.createHTML(t)}var ve=(e,t)=>{let n=e.length-1,r=[],i,a=t===2?`<svg>`:t===3?`<math>`:``,o=D;for(let t=0;t<n;t++){let n=e[t],s,c,l=-1,u=0;for(;u<n.length&&(o.lastIndex=u,c=o.exec(n),c!==null);)u=o.lastIndex,o===D?c[1]===`!--`?o=de:c[1]===void 0?c[2]===void 0?c[3]!==void 0&&(o=O):(he.test(c[2])&&(i=RegExp(`</`+c[2],`g`)),o=O):o=fe:o===O?c[0]===`>`?(o=i??D,l=-1):c[1]===void 0?l=-2:(l=o.lastIndex-c[2].length,s=c[1],o=c[3]===void 0?O:c[3]===`"`?me:pe):o===me||o===pe?o=O:o===de||o===fe?o=D:(o=O,i=void 0);let d=o===O&&e[t+1].startsWith(`/>`)?` `:``;a+=o===D?n+se:l>=0?(r.push(s),n.slice(0,l)+ae+n.slice(l)+C+d):n+C+(l===-2?t:d)}return[_e(e,a+(e[n]||`<?>`)+(t===2?`</svg>`:t===3?`</math>`:``)),r]},ye=class e{constructor({strings:t,_$litType$:n},r){let i;this.parts=[];let a=0,o=0,s=t.length-1,c=this.parts,[l,u]=ve(t,n);if(this.el=e.createElement(l,r),M.currentNode=this.el.content,n===2||n===3){let e=this.el.content.firstChild;e.replaceWith(...e.childNodes)}for(;(i=M.nextNode())!==null&&c.length<s;){if(i.nodeType===1){if(i.hasAttributes())for(let e of i.getAttributeNames())if(e.endsWith(ae)){let t=u[o++],n=i.getAttribute(e).split(C),r=/([.?@])?(.*)/.exec(t);c.push({type:1,index:a,name:r[2],strings:n,ctor:r[1]===`.`?Se:r[1]===`?`?Ce:r[1]===`@`?we:P}),i.removeAttribute(e)}else e.startsWith(C)&&(c.push({type:6,index:a}),i.removeAttribute(e));if(he.test(i.tagName)){let e=i.textContent.split(C),t=e.length-1;if(t>0){i.textContent=S?S.emptyScript:``;for(let n=0;n<t;n++)i.append(e[n],T()),M.nextNode(),c.push({type:2,index:++a});i.append(e[t],T())}}}else if(i.nodeType===8){if(i.data===oe)c.push({type:2,index:a});else{let e=-1;for(;(e=i.data.indexOf(C,e+1))!==-1;)c.push({type:7,index:a}),e+=C.length-1}}a++}}static createElement(e,t){let n=w.createElement(`template`);return n.innerHTML=e,n}};function N(e,t,n=e,r){if(t===A)return t;let i=r===void 0?n._$Cl:n._$Co?.[r],a=E(t)?void 0:t._$litDirective$;return i?.constructor!==a&&(i?._$AO?.(!1),a===void 0?i=void 0:(i=new a(e),i._$AT(e,n,r)),r===void 0?n._$Cl=i:(n._$Co??=[])[r]=i),i!==void 0&&(t=N(e,i._$AS(e,t.values),i,r)),t}var be=class{constructor(e,t){this._$AV=[],this._$AN=void 0,this._$AD=e,this._$AM=t}get parentNode(){return this._$AM.parentNode}get _$AU(){return this._$AM._$AU}u(e){let{el:{content:t},parts:n}=this._$AD,r=(e?.creationScope??w).importNode(t,!0);M.currentNode=r;let i=M.nextNode(),a=0,o=0,s=n[0];for(;s!==void 0;){if(a===s.index){let t;s.type===2?t=new xe(i,i.nextSibling,this,e):s.type===1?t=new s.ctor(i,s.name,s.strings,this,e):s.type===6&&(t=new Te(i,this,e)),this._$AV.push(t),s=n[++o]}a!==s?.index&&(i=M.nextNode(),a++)}return M.currentNode=w,r}p(e){let t=0;for(let n of this._$AV)n!==void 0&&(n.strings===void 0?n._$AI(e[t]):(n._$AI(e,n,t),t+=n.strings.length-2)),t++}},xe=class e{get _$AU(){return this._$AM?._$AU??this._$Cv}constructor(e,t,n,r){this.type=2,this._$AH=j,this._$AN=void 0,this._$AA=e,this._$AB=t,this._$AM=n,this.options=r,this._$Cv=r?.isConnected??!0}get parentNode(){let e=this._$AA.parentNode,t=this._$AM;return t!==void 0&&e?.nodeType===11&&(e=t.parentNode),e}get startNode(){return this._$AA}get endNode(){return this._$AB}_$AI(e,t=this){e=N(this,e,t),E(e)?e===j||e==null||e===``?(this._$AH!==j&&this._$AR(),this._$AH=j):e!==this._$AH&&e!==A&&this._(e):e._$litType$===void 0?e.nodeType===void 0?le(e)?this.k(e):this._(e):this.T(e):this.$(e)}O(e){return this._$AA.parentNode.insertBefore(e,this._$AB)}T(e){this._$AH!==e&&(this._$AR(),this._$AH=this.O(e))}_(e){this._$AH!==j&&E(this._$AH)?this._$AA.nextSibling.data=e:this.T(w.createTextNode(e)),this._$AH=e}$(e){let{values:t,_$litType$:n}=e,r=typeof n==`number`?this._$AC(e):(n.el===void 0&&(n.el=ye.createElement(_e(n.h,n.h[0]),this.options)),n);if(this._$AH?._$AD===r)this._$AH.p(t);else{let e=new be(r,this),n=e.u(this.options);e.p(t),this.T(n),this._$AH=e}}_$AC(e){let t=ge.get(e.strings);return t===void 0&&ge.set(e.strings,t=new ye(e)),t}k(t){ce(this._$AH)||(this._$AH=[],this._$AR());let n=this._$AH,r,i=0;for(let a of t)i===n.length?n.push(r=new e(this.O(T()),this.O(T()),this,this.options)):r=n[i],r._$AI(a),i++;i<n.length&&(this._$AR(r&&r._$AB.nextSibling,i),n.length=i)}_$AR(e=this._$AA.nextSibling,t){for(this._$AP?.(!1,!0,t);e!==this._$AB;){let t=re(e).nextSibling;re(e).remove(),e=t}}setConnected(e){this._$AM===void 0&&(this._$Cv=e,this._$AP?.(e))}},P=class{get tagName(){return this.element.tagName}get _$AU(){return this._$AM._$AU}constructor(e,t,n,r,i){this.type=1,this._$AH=j,this._$AN=void 0,this.element=e,this.name=t,this._$AM=r,this.options=i,n.length>2||n[0]!==``||n[1]!==``?(this._$AH=Array(n.length-1).fill(new String),this.strings=n):this._$AH=j}_$AI(e,t=this,n,r){let i=this.strings,a=!1;if(i===void 0)e=N(this,e,t,0),a=!E(e)||e!==this._$AH&&e!==A,a&&(this._$AH=e);else{let r=e,o,s;for(e=i[0],o=0;o<i.length-1;o++)s=N(this,r[n+o],t,o),s===A&&(s=this._$AH[o]),a||=!E(s)||s!==this._$AH[o],s===j?e=j:e!==j&&(e+=(s??``)+i[o+1]),this._$AH[o]=s}a&&!r&&this.j(e)}j(e){e===j?this.element.removeAttribute(this.name):this.element.setAttribute(this.name,e??``)}},Se=class extends P{constructor(){super(...arguments),this.type=3}j(e){this.element[this.name]=e===j?void 0:e}},Ce=class extends P{constructor(){super(...arguments),this.type=4}j(e){this.element.toggleAttribute(this.name,!!e&&e!==j)}},we=class extends P{constructor(e,t,n,r,i){super(e,t,n,r,i),this.type=5}_$AI(e,t=this){if((e=N(this,e,t,0)??j)===A)return;let n=this._$AH,r=e===j&&n!==j||e.capture!==n.capture||e.once!==n.once||e.passive!==n.passive,i=e!==j&&(n===j||r);r&&this.element.removeEventListener(this.name,this,n),i&&this.element.addEventListener(this.name,this,e),this._$AH=e}handleEvent(e){typeof this._$AH==`function`?this._$AH.call(this.options?.host??this.element,e):this._$AH.handleEvent(e)}},Te=class{constructor(e,t,n){this.element=e,this.type=6,this._$AN=void 0,this._$AM=t,this.options=n}get _$AU(){return this._$AM._$AU}_$AI(e){N(this,e)}};(0,ne.litHtmlPolyfillSupport)?.(ye,xe),(ne.litHtmlVersions??=[]).push(`3.3.3`);var Ee=(e,t,n)=>{let r=n?.renderBefore??t,i=r._$litPart$;if(i===void 0){let e=n?.renderBefore??null;r._$litPart$=i=new xe(t.insertBefore(T(),e),e,void 0,n??{})}return i._$AI(e),i},De=globalThis,F=class extends x{constructor(){super(...arguments),this.renderOptions={host:this},this._$Do=void 0}createRenderRoot(){let e=super.createRenderRoot();return this.renderOptions.renderBefore??=e.firstChild,e}update(e){let t=this.render();this.hasUpdated||(this.renderOptions.isConnected=this.isConnected),super.update(e),this._$Do=Ee(t,this.renderRoot,this.renderOptions)}connectedCallback(){super.connectedCallback(),this._$Do?.setConnected(!0)}disconnectedCallback(){super.disconnectedCallback(),this._$Do?.setConnected(!1)}render(){return A}};F._$litElement$=!0,F.finalized=!0,De.litElementHydrateSupport?.({LitElement:F}),(0,De.litElementPolyfillSupport)?.({LitElement:F}),(De.litElementVersions??=[]).push(`4.2.2`);var Oe={attribute:!0,type:String,converter:b,reflect:!1,hasChanged:ee},ke=(e=Oe,t,n)=>{let{kind:r,metadata:i}=n,a=globalThis.litPropertyMetadata.get(i);if(a===void 0&&globalThis.litPropertyMetadata.set(i,a=new Map),r===`setter`&&((e=Object.create(e)).wrapped=!0),a.set(n.name,e),r===`accessor`){let{name:r}=n;return{set(n){let i=t.get.call(this);t.set.call(this,n),this.requestUpdate(r,i,e,!0,n)},init(t){return t!==void 0&&this.C(r,void 0,e,t),t}}}if(r===`setter`){let{name:r}=n;return function(n){let i=this[r];t.call(this,n),this.requestUpdate(r,i,e,!0,n)}}throw Error(`Unsupported decorator location: `+r)};function I(e){return(t,n)=>typeof n==`object`?ke(e,t,n):((e,t,n)=>{let r=t.hasOwnProperty(n);return t.constructor.createProperty(n,e),r?Object.getOwnPropertyDescriptor(t,n):void 0})(e,t,n)}function L(e){return I({...e,state:!0,attribute:!1})}var Ae=(e,t,n)=>(n.configurable=!0,n.enumerable=!0,Reflect.decorate&&typeof t!=`object`&&Object.defineProperty(e,t,n),n);function je(e,t){return(n,r,i)=>{let a=t=>t.renderRoot?.querySelector(e)??null;if(t){let{get:e,set:t}=typeof r==`object`?n:i??(()=>{let e=Symbol();return{get(){return this[e]},set(t){this[e]=t}}})();return Ae(n,r,{get(){let n=e.call(this);return n===void 0&&(n=a(this),(n!==null||this.hasUpdated)&&t.call(this,n)),n}})}return Ae(n,r,{get(){return a(this)}})}}function Me(e){let t=Number.parseInt(e.slice(1),16);return[(t>>16&255)/255,(t>>8&255)/255,(t&255)/255]}var Ne={diverging:[`#2166ac`,`#4393c3`,`#92c5de`,`#d1e5f0`,`#f7f7f7`,`#fddbc7`,`#f4a582`,`#d6604d`,`#b2182b`].map(Me),sequential:[`#440154`,`#472d7b`,`#3b528b`,`#2c728e`,`#21918c`,`#28ae80`,`#5ec962`,`#addc30`,`#fde725`].map(Me),colorblind:[`#542788`,`#8073ac`,`#b2abd2`,`#d8daeb`,`#f7f7f7`,`#fee0b6`,`#fdb863`,`#e08214`,`#b35806`].map(Me)};function Pe(e){return e!==`sequential`}function R(e,t){let n=Math.min(1,Math.max(0,t))*(e.length-1),r=Math.min(e.length-2,Math.floor(n)),i=n-r,a=e[r]??[0,0,0],o=e[r+1]??a;return[a[0]+(o[0]-a[0])*i,a[1]+(o[1]-a[1])*i,a[2]+(o[2]-a[2])*i]}function Fe(e,t){let n;return n=Pe(e.scale)?t<=e.comfort?.5*((t-e.min)/(e.comfort-e.min)):.5+.5*((t-e.comfort)/(e.max-e.comfort)):(t-e.min)/(e.max-e.min),n=Math.min(1,Math.max(0,n)),e.discrete&&(n=(Math.min(e.steps-1,Math.floor(n*e.steps))+.5)/e.steps),n}function Ie(e,t){return R(Ne[e.scale],Fe(e,t))}function Le(e,t){return Pe(e.scale)?t<=.5?e.min+(e.comfort-e.min)*(t/.5):e.comfort+(e.max-e.comfort)*((t-.5)/.5):e.min+(e.max-e.min)*t}function Re(e,t){return e===`humidity`?{min:20,max:80,comfort:50}:t===`°F`?{min:61,max:79,comfort:70}:{min:16,max:26,comfort:21}}function ze(e,t,n){let r=Re(t,n),i=e.min??r.min,a=e.max??r.max;i<a||(e.min===void 0?i=a-(r.max-r.min):a=i+(r.max-r.min));let o=e.comfort??r.comfort;return o>i&&o<a||(o=(i+a)/2),{scale:e.scale,min:i,max:a,comfort:o,steps:e.steps,discrete:e.discrete}}function Be(e){let t=e=>Math.round(Math.min(1,Math.max(0,e))*255);return`rgb(${t(e[0])}, ${t(e[1])}, ${t(e[2])})`}function Ve(e,t){let n=Ne[e.scale],r=[];if(e.discrete)for(let t=0;t<e.steps;t+=1){let i=Be(R(n,(t+.5)/e.steps)),a=(t/e.steps*100).toFixed(2),o=((t+1)/e.steps*100).toFixed(2);r.push(`${i} ${a}%`,`${i} ${o}%`)}else for(let e=0;e<=16;e+=1)r.push(`${Be(R(n,e/16))} ${(e/16*100).toFixed(2)}%`);let i=e.discrete?e.steps+1:5,a=[];for(let t=0;t<i;t+=1){let n=t/(i-1);a.push({value:Le(e,n),position:n})}let o=null,s=null;for(let n of t)n!==null&&(n<e.min&&(o===null||n<o)&&(o=n),n>e.max&&(s===null||n>s)&&(s=n));return{gradient:`to right, ${r.join(`, `)}`,ticks:a,below:o,above:s}}var He=`roomcanvas-card`,Ue=`RoomCanvas`,We=`Your home in 3D, coloured by its temperature or humidity.`,Ge=`https://github.com/roomcanvas/roomcanvas#readme`,Ke=[`rooms`,`surfaces`,`volume`,`slice`,`plain`],qe=[`temperature`,`humidity`],Je=`rooms`,Ye=`temperature`,Xe=[`diverging`,`sequential`,`colorblind`],Ze=[`hidden`,`faded`,`shown`],Qe=`diverging`,$e=`hidden`,et=[.3,6],tt=[2,20],nt=`roomcanvas-bundle`;function rt(e){let t=e;if(typeof t!=`object`||!t||typeof t.bundle!=`object`)throw Error(`the integration sent no home bundle.`);let n=t.bundle;if(n.format!==`roomcanvas-bundle`||n.version!==1)throw Error(`the home bundle has format ${JSON.stringify(n.format)} version ${JSON.stringify(n.version)}; this card reads ${nt} version 1. Update the card or rebuild the bundle.`);for(let e of[`model.glb`,`structure.gltf`])if(typeof t.files?.[e]!=`string`)throw Error(`the home has no ${e}.`);return t}function it(e,t){let n=e?.code,r=e?.message;return n===`ambiguous_entry`?`there are several RoomCanvas homes; set 'entry' in the card's configuration to the one to show.`:n===`no_entry`?t===void 0?`no RoomCanvas home is set up yet: add the RoomCanvas integration first.`:`there is no RoomCanvas home with entry id '${t}'.`:n===`unknown_command`?`the RoomCanvas integration is not loaded (or too old for this card); restart Home Assistant after installing it.`:typeof r==`string`&&r!==``?`the home could not be loaded (${r}).`:e instanceof Error?`the home could not be loaded (${e.message}).`:`the home could not be loaded.`}function at(e,t){return e===`humidity`?`%`:t.config.unit_system.temperature===`°F`?`°F`:`°C`}function z(e,t,n=`en`){if(e===null)return`–`;let r=t===`%`?0:1,i=new Intl.NumberFormat(n,{minimumFractionDigits:r,maximumFractionDigits:r}).format(e);return t===`%`?`${i} %`:`${i} ${t}`}function ot(e){let t=e;return typeof t==`object`&&!!t&&t.format===`roomcanvas-distance-atlas`&&t.version===1&&t.encoding===`x-delta-u16`&&t.grid?.axis_order===`zyx`&&t.tiles?.slice_axis===`z`}var B=new Map,st=4;async function ct(e,t){let n;try{n=await e.callWS(t===void 0?{type:`roomcanvas/home`}:{type:`roomcanvas/home`,entry_id:t})}catch(e){throw Error(it(e,t),{cause:e})}return rt(n)}async function lt(e,t,n,r){let i=B.get(n);if(i!==void 0)return r(i.byteLength),i;let a;try{a=await e.fetchWithAuth(n)}catch(e){throw Error(`${t} could not be fetched (${e instanceof Error?e.message:String(e)}).`,{cause:e})}if(!a.ok)throw Error(`${t} could not be fetched (HTTP ${a.status}).`);let o;if(a.body===null)o=await a.arrayBuffer(),r(o.byteLength);else{let e=a.body.getReader(),t=[],n=0;for(;;){let{done:i,value:a}=await e.read();if(i)break;t.push(a),n+=a.byteLength,r(a.byteLength)}let i=new Uint8Array(n),s=0;for(let e of t)i.set(e,s),s+=e.byteLength;o=i.buffer}return B.size>=st&&B.clear(),B.set(n,o),o}async function ut(e,t,n,r=[]){let i=[`model.glb`,`structure.gltf`,...r],a=i.reduce((e,n)=>e+(t.bundle.files[n]?.size??0),0),o=0;n(0,a);let s=e=>{o+=e,n(Math.min(o,a),a)},[c,l,...u]=await Promise.all(i.map(n=>{let r=t.files[n];if(r===void 0)throw Error(`the home has no ${n}.`);return lt(e,n,r,s)}));if(c===void 0||l===void 0)throw Error(`the home has no model.`);let d={};return r.forEach((e,t)=>{let n=u[t];n!==void 0&&(d[e]=n)}),{home:t,model:c,structure:l,distanceImages:d}}var dt=[500,1e3,2e3,5e3,1e4],ft=class{constructor(e,t){this.onValues=e,this.onError=t,this.generation=0,this.attempts=0,this.reloaded=!1}start(e,t){this.stop();let n=++this.generation,r=()=>{this.retryTimer=void 0,e.subscribeMessage(e=>{if(n===this.generation){if(`values`in e){this.attempts=0;let t=this.reloaded;this.reloaded=!1,this.onValues(e.values,t)}else this.unsubscribe=void 0,this.reloaded=!0,this.retry(r)}},{type:`roomcanvas/subscribe`,entry_id:t},{resubscribe:!0}).then(e=>{n===this.generation?this.unsubscribe=e:e().catch(()=>void 0)}).catch(e=>{n===this.generation&&(this.onError(e),this.retry(r))})};r()}retry(e){let t=dt[Math.min(this.attempts,dt.length-1)]??1e4;this.attempts+=1,this.retryTimer=setTimeout(e,t)}stop(){this.generation+=1,this.retryTimer!==void 0&&clearTimeout(this.retryTimer),this.retryTimer=void 0,this.attempts=0,this.reloaded=!1;let e=this.unsubscribe;this.unsubscribe=void 0,e!==void 0&&e().catch(()=>void 0)}};function pt(e,t,n){let r={};for(let i of t){let t=e?.rooms[i.id]?.[n];r[i.id]=t?.value??null}return r}function mt(e,t,n){let r={};for(let i of t){let t=e?.sensors[i.sensor]?.[n]?.value;r[i.sensor]=typeof t==`number`?t:null}return r}function ht(e,t,n){let r={};for(let i of t){let t=e?.rooms[i.id]?.[n];r[i.id]=t===void 0||t.boundary===null?null:{value:t.boundary,gain:t.boundary_gain}}return r}var gt=.5;function _t(e,t,n,r,i,a=!1){if(i===null||!Number.isFinite(i))return null;if(t.outdoor||e.rule===`outdoor`)return{value:i,gain:1};let o=e.rooms[t.id];return o===void 0?null:o.always_open||a?{value:i,gain:1}:n!==`temperature`||r===null||!Number.isFinite(r)?null:{value:r-o.k*(r-i),gain:e.closed_gain}}var vt=[`extremes`,`fog`,`threshold`],yt=`extremes`,bt=[.02,.95],xt=[.05,3],St={extremes:0,fog:1,threshold:2},Ct=.2,wt=.5;function Tt(e){return-Math.log1p(-Math.min(.999,Math.max(0,e)))+0}function Et(e,t){return(e+t)/2}function Dt(e){let t=Tt(e.opacity)*(e.transfer===`fog`?wt:1);return[St[e.transfer],e.threshold,t,Ct]}var Ot=[`24h`,`7d`,`30d`,`365d`],kt={"24h":86400,"7d":604800,"30d":2592e3,"365d":31536e3},At=[`5minute`,`hour`,`day`,`week`,`month`],jt=[`mean`,`min`,`max`],Mt={"5minute":300,hour:3600,day:86400,week:604800,month:2630016};function Nt(e){let t=e.end-e.start;return t<=3024e3?`hour`:t<=3456e4?`day`:t<=158112e3?`week`:`month`}function Pt(e,t){let n=Math.ceil(t/3600)*3600;return{start:n-kt[e],end:n}}function Ft(e,t){let n=0,r=e.start.length-1;for(;n<=r;){let i=n+r>>1;if(t<(e.start[i]??0))r=i-1;else if(t>=(e.end[i]??0))n=i+1;else return i}return-1}function V(e,t){if(e===void 0)return null;let n=Ft(e,t);if(n<0)return null;let r=e.start[n]??0,i=e.end[n]??0,a=e.value[n]??0,o=(r+i)/2,s=t<o?n-1:n+1,c=t<o?e.end[s]===r:e.start[s]===i;if(s<0||s>=e.start.length||!c)return a;let l=((e.start[s]??0)+(e.end[s]??0))/2,u=e.value[s]??a,d=(t-o)/(l-o);return a+(u-a)*d}function It(e){let t=new Set;for(let n of Object.values(e))if(n!==void 0)for(let e of n.start)t.add(e);return[...t].sort((e,t)=>e-t)}function Lt(e){let t=new Map;for(let n of e)for(let[e,r]of Object.entries(n.series)){if(r===void 0)continue;let n=t.get(e)??[];r.start.forEach((e,t)=>n.push([e,r.end[t]??e,r.value[t]??0])),t.set(e,n)}let n={};for(let[e,r]of t){r.sort((e,t)=>e[0]-t[0]);let t=r.filter((e,t)=>t===0||e[0]!==r[t-1]?.[0]);n[e]={start:t.map(e=>e[0]),end:t.map(e=>e[1]),value:t.map(e=>e[2])}}return n}function Rt(e,t,n,r){let i={},a={};for(let[o,s]of Object.entries(t.rooms)){let t=s?.[n];i[o]=t===void 0?null:V(e[t],r);let c=s?.window;c!==void 0&&(a[o]=V(e[c],r))}let o={};for(let[i,a]of Object.entries(t.sensors)){let t=a?.[n];o[i]=t===void 0?null:V(e[t],r)}let s=t.outdoor[n];return{rooms:i,windows:a,sensors:o,outdoor:s===void 0?null:V(e[s],r)}}function zt(e,t){let n=t===`hour`?604800:t===`5minute`?86400:1/0;if(!Number.isFinite(n))return[{...e}];let r=[];for(let t=Math.floor(e.start/n)*n;t<e.end;t+=n)r.push({start:Math.max(e.start,t),end:Math.min(e.end,t+n)});return r}function Bt(e,t){let n=e.findIndex(e=>t>=e.start&&t<e.end);return n>=0?n:t<(e[0]?.start??0)?0:e.length-1}var Vt=[.5,1,2,4,8,16],H=[.1,60],Ht=[`above`,`below`],Ut=[`time_bar`,`history_range`,`speed`,`threshold`,`threshold_direction`],Wt=e=>e.map(e=>`'${e}'`).join(`, `);function Gt(e){let t=e.time_bar;if(t!==void 0&&typeof t!=`boolean`)throw Error(`RoomCanvas card: 'time_bar' must be true or false (got ${JSON.stringify(t)}).`);let n=e.history_range,r=Ot.find(e=>e===n);if(n!==void 0&&r===void 0)throw Error(`RoomCanvas card: 'history_range' must be one of ${Wt(Ot)} (got ${JSON.stringify(n)}).`);let i=e.speed;if(i!==void 0&&(typeof i!=`number`||!Number.isFinite(i)||i<H[0]||i>H[1]))throw Error(`RoomCanvas card: 'speed' must be a number of steps per second between ${H[0]} and ${H[1]} (got ${JSON.stringify(i)}).`);let a=e.threshold;if(a!==void 0&&(typeof a!=`number`||!Number.isFinite(a)))throw Error(`RoomCanvas card: 'threshold' must be a number (got ${JSON.stringify(a)}).`);let o=e.threshold_direction,s=Ht.find(e=>e===o);if(o!==void 0&&s===void 0)throw Error(`RoomCanvas card: 'threshold_direction' must be one of ${Wt(Ht)} (got ${JSON.stringify(o)}).`);return{time_bar:t??!0,history_range:r??`24h`,speed:i??2,threshold:a,threshold_direction:s??`above`}}var Kt=[`name`,`position`,`target`],U=`RoomCanvas card:`;function qt(e){return typeof e==`object`&&!!e&&!Array.isArray(e)}function Jt(e,t){if(!Array.isArray(e)||e.length!==3||!e.every(e=>typeof e==`number`&&Number.isFinite(e)))throw Error(`${U} '${t}' must be a list of three numbers [x, y, z] in metres (got ${JSON.stringify(e)}).`);return[e[0],e[1],e[2]]}function Yt(e){if(e===void 0)return[];if(!Array.isArray(e))throw Error(`${U} 'views' must be a list of views, each with 'name', 'position' and 'target' (got ${JSON.stringify(e)}).`);if(e.length>20)throw Error(`${U} 'views' may hold at most 20 views (got ${e.length}).`);let t=new Set;return e.map((e,n)=>{let r=`views[${n}]`;if(!qt(e))throw Error(`${U} '${r}' must be a mapping with 'name', 'position' and 'target' (got ${JSON.stringify(e)}).`);let i=Object.keys(e).filter(e=>!Kt.includes(e));if(i.length>0)throw Error(`${U} '${r}' has unknown key${i.length>1?`s`:``} ${i.map(e=>`'${e}'`).join(`, `)}; allowed keys are 'name', 'position', 'target'.`);let a=e.name;if(typeof a!=`string`||a.trim()===``)throw Error(`${U} '${r}.name' must be a non-empty string.`);if(t.has(a))throw Error(`${U} '${r}.name' repeats the view name '${a}'.`);t.add(a);let o=Jt(e.position,`${r}.position`),s=Jt(e.target,`${r}.target`);if(Math.hypot(o[0]-s[0],o[1]-s[1],o[2]-s[2])<.01)throw Error(`${U} '${r}': 'position' and 'target' must not be the same point.`);return{name:a,position:o,target:s}})}function Xt(e,t){if(e!==void 0){if(typeof e!=`string`||e.trim()===``)throw Error(`${U} 'view' must be the name of one of 'views' (got ${JSON.stringify(e)}).`);if(!t.some(t=>t.name===e)){let n=t.map(e=>`'${e.name}'`).join(`, `);throw Error(`${U} 'view' must be the name of one of 'views'`+(t.length===0?`, but there are no views`:` (${n})`)+` (got ${JSON.stringify(e)}).`)}return e}}function Zt(e){return[Qt(e[0]),Qt(e[1]),Qt(e[2])]}function Qt(e){let t=Math.round(e*1e3)/1e3;return Object.is(t,-0)?0:t}function $t(e){return/^[A-Za-z0-9][A-Za-z0-9 _.()/-]*$/.test(e)&&!/^(true|false|null|yes|no|on|off|~)$/i.test(e)&&!/^[-+.\d]/.test(e)&&!e.endsWith(` `)?e:JSON.stringify(e)}function en(e){let t=e=>`[${Zt(e).join(`, `)}]`;return`- name: ${$t(e.name)}\n  position: ${t(e.position)}\n  target: ${t(e.target)}\n`}function tn(e){for(let t=1;;t+=1){let n=`View ${t}`;if(!e.includes(n))return n}}function nn(e){return`roomcanvas-card.views.${e}`}var rn=class{constructor(e,t){this.storage=e,this.entryId=t}list(){let e;try{e=this.storage?.getItem(nn(this.entryId))??null}catch{return[]}if(e===null)return[];try{return Yt(JSON.parse(e))}catch{return[]}}save(e,t,n=[]){let r=this.list();if(r.length>=20)return;let i={name:tn([...n,...r.map(e=>e.name)]),position:Zt(e),target:Zt(t)};return this.write([...r,i])?i:void 0}remove(e){let t=this.list(),n=t.filter(t=>t.name!==e);n.length!==t.length&&this.write(n)}write(e){try{return e.length===0?this.storage?.removeItem(nn(this.entryId)):this.storage?.setItem(nn(this.entryId),JSON.stringify(e)),this.storage!==void 0}catch{return!1}}},an=[`type`,`entry`,`title`,`mode`,`quantity`,`scale`,`min`,`max`,`comfort`,`steps`,`discrete`,`wall_height`,`ceiling`,`labels`,`sensors`,`transfer`,`opacity`,`slice_height`,...Ut,`views`,`view`],on=[`grid_options`,`layout_options`,`view_layout`,`visibility`],sn=`custom:${He}`;function cn(e){return typeof e==`object`&&!!e&&!Array.isArray(e)}function ln(e,t){let n=e[t];if(n!==void 0){if(typeof n!=`string`||n.trim()===``)throw Error(`RoomCanvas card: '${t}' must be a non-empty string.`);return n}}function W(e,t,n,r){let i=e[t];if(i===void 0)return r;let a=n.find(e=>e===i);if(a===void 0)throw Error(`RoomCanvas card: '${t}' must be one of ${n.map(e=>`'${e}'`).join(`, `)} (got ${JSON.stringify(i)}).`);return a}function G(e,t,n,r=!1){let i=e[t];if(i!==void 0){if(typeof i!=`number`||!Number.isFinite(i)||r&&!Number.isInteger(i))throw Error(`RoomCanvas card: '${t}' must be ${r?`a whole number`:`a number`} (got ${JSON.stringify(i)}).`);if(n!==void 0&&(i<n[0]||i>n[1]))throw Error(`RoomCanvas card: '${t}' must be between ${n[0]} and ${n[1]} (got ${i}).`);return i}}function un(e,t,n){let r=e[t];if(r===void 0)return n;if(typeof r!=`boolean`)throw Error(`RoomCanvas card: '${t}' must be true or false (got ${JSON.stringify(r)}).`);return r}function dn(e){if(!cn(e))throw Error(`RoomCanvas card: the configuration must be a mapping of keys to values.`);let t=Object.keys(e).filter(e=>!an.includes(e)&&!on.includes(e));if(t.length>0)throw Error(`RoomCanvas card: unknown key${t.length>1?`s`:``} ${t.map(e=>`'${e}'`).join(`, `)}; allowed keys are ${an.map(e=>`'${e}'`).join(`, `)}.`);let n=e.type;if(typeof n!=`string`||n===``)throw Error(`RoomCanvas card: 'type' is required (use '${sn}').`);let r=G(e,`min`),i=G(e,`max`),a=G(e,`comfort`);if(r!==void 0&&i!==void 0&&!(r<i))throw Error(`RoomCanvas card: 'min' (${r}) must be below 'max' (${i}).`);if(a!==void 0&&(r!==void 0&&a<=r||i!==void 0&&a>=i))throw Error(`RoomCanvas card: 'comfort' (${a}) must lie between 'min' and 'max'.`);let o=Yt(e.views),s=Xt(e.view,o);return{type:n,entry:ln(e,`entry`),title:ln(e,`title`),mode:W(e,`mode`,Ke,Je),quantity:W(e,`quantity`,qe,Ye),scale:W(e,`scale`,Xe,Qe),min:r,max:i,comfort:a,steps:G(e,`steps`,tt,!0)??9,discrete:un(e,`discrete`,!1),wall_height:G(e,`wall_height`,et)??1.4,ceiling:W(e,`ceiling`,Ze,$e),labels:un(e,`labels`,!0),sensors:un(e,`sensors`,!0),transfer:W(e,`transfer`,vt,yt),opacity:G(e,`opacity`,bt)??.35,slice_height:G(e,`slice_height`,xt)??1.1,...Gt(e),views:o,view:s}}function fn(){return{type:sn,mode:Je,quantity:Ye}}var pn=`M17,18V5H7V18L12,15.82L17,18M17,3A2,2 0 0,1 19,5V21L12,18L5,21V5C5,3.89 5.9,3 7,3H17M11,7H13V9H15V11H13V13H11V11H9V9H11V7Z`,mn=`M19,21H8V7H19M19,5H8A2,2 0 0,0 6,7V21A2,2 0 0,0 8,23H19A2,2 0 0,0 21,21V7A2,2 0 0,0 19,5M16,1H4A2,2 0 0,0 2,3V17H4V3H16V1Z`,hn=e=>k`<svg viewBox="0 0 24 24" aria-hidden="true"><path d=${e} fill="currentColor" /></svg>`;function gn(e,t,n,r){return k`${e.length+t.length===0?j:k`<div class="views" role="toolbar" aria-label="Camera views">
          ${e.map(e=>k`<button
                type="button"
                class="view-chip"
                @click=${()=>{r.select(e)}}
              >
                ${e.name}
              </button>`)}
          ${t.map(e=>k`<span class="view-chip saved">
                <button
                  type="button"
                  class="view-name"
                  @click=${()=>{r.select(e)}}
                >
                  ${e.name}
                </button>
                <button
                  type="button"
                  class="view-copy"
                  title="Copy as YAML for the card's views"
                  aria-label="Copy ${e.name} as YAML"
                  @click=${()=>{r.copy(e)}}
                >
                  ${hn(mn)}
                </button>
                <button
                  type="button"
                  class="view-delete"
                  title="Delete this view"
                  aria-label="Delete ${e.name}"
                  @click=${()=>{r.remove(e)}}
                >
                  ×
                </button>
              </span>`)}
          ${n===void 0?j:k`<span class="view-notice">${n}</span>`}
        </div>`}
    <button
      class="save-view"
      type="button"
      title="Save this view"
      aria-label="Save this view"
      @click=${r.save}
    >
      ${hn(pn)}
    </button>`}function _n(e,t){return k`<div class="view-yaml" role="dialog" aria-label="View as YAML">
    <textarea readonly rows="3" .value=${e} @focus=${vn}></textarea>
    <button type="button" @click=${t}>Close</button>
  </div>`}function vn(e){e.target.select()}var yn=o`
  .views {
    position: absolute;
    top: 8px;
    left: 8px;
    right: 52px;
    display: flex;
    gap: 6px;
    overflow-x: auto;
    scrollbar-width: none;
    pointer-events: none;
  }
  .view-chip,
  .view-notice {
    pointer-events: auto;
    flex: none;
  }
  .view-chip {
    display: inline-flex;
    align-items: center;
    min-height: 32px;
    padding: 0 12px;
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    border-radius: 16px;
    font: inherit;
    font-size: 0.8125rem;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    opacity: 0.92;
    cursor: pointer;
  }
  .view-chip.saved {
    padding: 0 2px 0 0;
    border-style: dashed;
    cursor: default;
  }
  .view-chip.saved button {
    min-height: 30px;
    border: none;
    font: inherit;
    color: inherit;
    background: transparent;
    cursor: pointer;
  }
  .view-name {
    padding: 0 6px 0 12px;
  }
  .view-copy,
  .view-delete {
    width: 28px;
    padding: 0;
    color: var(--secondary-text-color, #727272) !important;
  }
  .view-copy svg {
    width: 16px;
    height: 16px;
    display: block;
    margin: auto;
  }
  .view-notice {
    align-self: center;
    font-size: 0.75rem;
    color: var(--secondary-text-color, #727272);
    white-space: nowrap;
  }
  /* A round button like the card's reset button (whose rule, later in the card's styles, it
     shares), under it: the element in the selector outweighs that rule's top. */
  button.save-view {
    top: 52px;
  }
  .save-view svg {
    width: 22px;
    height: 22px;
    display: block;
    margin: auto;
  }
  .view-yaml {
    position: absolute;
    left: 8px;
    right: 8px;
    bottom: 8px;
    z-index: 2;
    display: flex;
    gap: 6px;
    padding: 6px;
    border-radius: 8px;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    box-shadow: 0 2px 8px rgba(0, 0, 0, 0.3);
  }
  .view-yaml textarea {
    flex: 1 1 auto;
    font-family: monospace;
    font-size: 0.75rem;
    color: inherit;
    background: transparent;
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    resize: none;
  }
  .view-yaml button {
    border: none;
    font: inherit;
    color: var(--primary-color, #03a9f4);
    background: transparent;
    cursor: pointer;
  }
`,bn=80,xn=96;function Sn(e,t,n,r){let i=e.y<xn,a=Math.min(Math.max(e.x,bn),Math.max(bn,t-bn));return k`<div
      class="point-marker"
      style="left: ${e.x.toFixed(1)}px; top: ${e.y.toFixed(1)}px"
    ></div>
    <div
      class="point-bubble ${i?`below`:`above`}"
      role="dialog"
      aria-label="Value at this point"
      style="left: ${a.toFixed(1)}px; top: ${e.y.toFixed(1)}px"
      @pointerdown=${e=>{e.stopPropagation()}}
    >
      <div class="point-value">${e.value}</div>
      <div class="point-room">${e.roomName}</div>
      <div class="point-actions">
        ${e.entityId===void 0?null:k`<button type="button" class="point-details" @click=${n}>Details</button>`}
        <button type="button" class="point-close" aria-label="Close" @click=${r}>×</button>
      </div>
    </div>`}var Cn=o`
  .point-marker {
    position: absolute;
    width: 10px;
    height: 10px;
    margin: -6px 0 0 -6px;
    border-radius: 50%;
    border: 2px solid var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    pointer-events: none;
  }
  .point-bubble {
    position: absolute;
    z-index: 1;
    min-width: 96px;
    max-width: 150px;
    padding: 8px 10px 6px;
    border-radius: 8px;
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    box-shadow: 0 2px 8px rgba(0, 0, 0, 0.3);
    font-size: 0.8125rem;
    line-height: 1.3;
    text-align: center;
    transform: translate(-50%, calc(-100% - 12px));
  }
  .point-bubble.below {
    transform: translate(-50%, 12px);
  }
  .point-value {
    font-size: 1.125rem;
    font-weight: 600;
  }
  .point-room {
    color: var(--secondary-text-color, #727272);
  }
  .point-actions {
    display: flex;
    justify-content: center;
    gap: 4px;
    margin-top: 4px;
  }
  .point-actions button {
    min-height: 32px;
    padding: 0 10px;
    border: none;
    border-radius: 16px;
    font: inherit;
    color: var(--primary-color, #03a9f4);
    background: transparent;
    cursor: pointer;
  }
  .point-actions button:hover,
  .point-actions button:focus-visible {
    background: var(--secondary-background-color, rgba(127, 127, 127, 0.15));
  }
  .point-actions .point-close {
    min-width: 32px;
    padding: 0;
    font-size: 1.125rem;
    color: var(--secondary-text-color, #727272);
  }
`;function wn(e,t=window){let n=t.customCards??=[];n.some(t=>t.type===e.type)||n.push(e)}async function Tn(e,t,n=()=>customElements){let r=()=>{let r=n();r.get(e)||r.define(e,t)};r(),await n().whenDefined(`home-assistant`),r()}var En;function Dn(){try{return document.createElement(`canvas`).getContext(`webgl2`)}catch{return null}}function On(){if(En===void 0){let e=Dn();En=e!==null,e?.getExtension(`WEBGL_lose_context`)?.loseContext()}return En}var kn=new Map;function An(e){let t=kn.get(e);return t===void 0&&(t=new Intl.DateTimeFormat(`en-US`,{timeZone:e,hourCycle:`h23`,year:`numeric`,month:`2-digit`,day:`2-digit`,hour:`2-digit`,minute:`2-digit`,second:`2-digit`}),kn.set(e,t)),t}function jn(e,t){let n={};for(let r of An(t).formatToParts(new Date(e)))r.type!==`literal`&&(n[r.type]=Number(r.value));return n}function K(e,t){let n=jn(e,t);return Date.UTC(n.year??1970,(n.month??1)-1,n.day??1,n.hour??0,n.minute??0,n.second??0)-Math.floor(e/1e3)*1e3}function Mn(e,t){let n=jn(e*1e3,t),r=(e,t=2)=>String(e??0).padStart(t,`0`);return`${r(n.year,4)}-${r(n.month)}-${r(n.day)}T${r(n.hour)}:${r(n.minute)}`}function Nn(e,t){let n=/^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2})(?::(\d{2}))?$/.exec(e);if(n===null)return null;let[,r,i,a,o,s,c]=n,l=Date.UTC(Number(r),Number(i)-1,Number(a),Number(o),Number(s),Number(c??0));if(!Number.isFinite(l))return null;let u=[K(l-864e5,t),K(l,t)];u.sort((e,t)=>t-e);for(let e of u){let n=l-e;if(K(n,t)===e)return n/1e3}return(l-(u[1]??0))/1e3}function Pn(e,t,n,r=!1,i=!1){let a=t.time_format===`12`||t.time_format!==`24`&&void 0;return new Intl.DateTimeFormat(t.language,{timeZone:n,weekday:`short`,...i?{}:{day:`numeric`,month:`short`,year:`numeric`},hour:`2-digit`,minute:`2-digit`,...r?{second:`2-digit`}:{},...a===void 0?{}:{hour12:a}}).format(new Date(e*1e3))}function q(e,t,n,r){var i=arguments.length,a=i<3?t:r===null?r=Object.getOwnPropertyDescriptor(t,n):r,o;if(typeof Reflect==`object`&&typeof Reflect.decorate==`function`)a=Reflect.decorate(e,t,n,r);else for(var s=e.length-1;s>=0;s--)(o=e[s])&&(a=(i<3?o(a):i>3?o(t,n,a):o(t,n))||a);return i>3&&a&&Object.defineProperty(t,n,a),a}var Fn={"24h":`Last 24 hours`,"7d":`Last 7 days`,"30d":`Last 30 days`,"365d":`Last year`,custom:`Custom…`},In={"5minute":`5 minutes`,hour:`Hour`,day:`Day`,week:`Week`,month:`Month`},Ln={mean:`Mean`,min:`Minimum`,max:`Maximum`},J=class extends F{constructor(...e){super(...e),this.revision=0,this.unit=``}timeZone(){let e=Intl.DateTimeFormat().resolvedOptions().timeZone;return this.hass?.locale?.time_zone===`local`?e:this.hass?.config.time_zone??e}render(){let e=this.controller;if(e===void 0)return j;let t=this.hass?.locale??{language:this.hass?.language??`en`},n=this.timeZone(),r=e.mode===`history`,i=Pn(e.shownTimeMs()/1e3,t,n,!1,!r);return k`
      <div class="row">
        <div class="modes" role="group" aria-label="Time">
          <button
            type="button"
            class="mode live"
            aria-pressed=${!r}
            @click=${()=>{e.setMode(`live`)}}
          >
            Live
          </button>
          <button
            type="button"
            class="mode history"
            aria-pressed=${r}
            @click=${()=>{e.setMode(`history`)}}
          >
            History
          </button>
        </div>
        ${r?k`
                <select
                  class="range"
                  aria-label="Range"
                  @change=${t=>{e.setPreset(t.target.value)}}
                >
                  ${[...Ot,`custom`].map(t=>k`<option value=${t} ?selected=${t===e.preset}>
                        ${Fn[t]}
                      </option>`)}
                </select>
                <select
                  class="resolution"
                  aria-label="Interval"
                  @change=${t=>{e.setResolution(t.target.value)}}
                >
                  <option value="auto" ?selected=${e.autoResolution}>
                    Auto (${In[e.resolution].toLowerCase()})
                  </option>
                  ${At.map(t=>k`<option value=${t} ?selected=${!e.autoResolution&&t===e.resolution}>
                        ${In[t]}
                      </option>`)}
                </select>
                <select
                  class="aggregate"
                  aria-label="Aggregate"
                  @change=${t=>{e.setAggregate(t.target.value)}}
                >
                  ${jt.map(t=>k`<option value=${t} ?selected=${t===e.aggregate}>
                        ${Ln[t]}
                      </option>`)}
                </select>
              `:k`<span class="time live-time">${i}</span>`}
      </div>
      ${r&&e.preset===`custom`?this.renderCustomRange(e,n):j}
      ${r?this.renderPlayback(e,i):j}
      ${r?this.renderThreshold(e):j}
      ${r&&e.error!==null?k`<p class="error" role="status">${e.error}</p>`:r&&e.loading?k`<p class="note" role="status">Loading the history…</p>`:j}
    `}renderCustomRange(e,t){let n=()=>{let n=this.renderRoot,r=n.querySelector(`input.start`)?.value??``,i=n.querySelector(`input.end`)?.value??``,a=Nn(r,t),o=Nn(i,t);a!==null&&o!==null&&e.setRange({start:a,end:o})};return k`<div class="row custom">
      <label
        >From
        <input
          class="start"
          type="datetime-local"
          .value=${Mn(e.range.start,t)}
          @change=${n}
      /></label>
      <label
        >to
        <input
          class="end"
          type="datetime-local"
          .value=${Mn(e.range.end,t)}
          @change=${n}
      /></label>
    </div>`}renderPlayback(e,t){let n=e.playing;return k`<div class="row playback">
        <button
          type="button"
          class="play"
          aria-label=${n?`Pause`:`Play`}
          title=${n?`Pause`:`Play`}
          @click=${()=>{n?e.pause():e.play()}}
        >
          <svg viewBox="0 0 24 24" aria-hidden="true">
            <path
              d=${n?`M6 5h4v14H6zm8 0h4v14h-4z`:`M8 5v14l11-7z`}
              fill="currentColor"
            />
          </svg>
        </button>
        <input
          class="slider"
          type="range"
          aria-label="Shown time"
          min=${e.range.start}
          max=${e.range.end}
          step=${Mt[e.resolution]>=86400?3600:300}
          .value=${String(e.time)}
          @input=${t=>{e.setTime(Number(t.target.value))}}
        />
        <select
          class="speed"
          aria-label="Speed (steps per second)"
          @change=${t=>{e.setSpeed(Number(t.target.value))}}
        >
          ${[...new Set([...Vt,e.speed])].sort((e,t)=>e-t).map(t=>k`<option value=${t} ?selected=${t===e.speed}>${t}×</option>`)}
        </select>
        <label class="loop" title="Loop"
          ><input
            type="checkbox"
            .checked=${e.loop}
            @change=${t=>{e.setLoop(t.target.checked)}}
          />Loop</label
        >
      </div>
      <div class="row">
        <span class="time shown-time" aria-live="off">${t}</span>
      </div>`}renderThreshold(e){let t=e.threshold;return k`<div class="row threshold">
      <label
        ><input
          class="threshold-toggle"
          type="checkbox"
          .checked=${t.enabled}
          @change=${t=>{e.setThreshold({enabled:t.target.checked})}}
        />Time</label
      >
      <select
        class="direction"
        aria-label="Above or below"
        @change=${t=>{e.setThreshold({below:t.target.value===`below`})}}
      >
        <option value="above" ?selected=${!t.below}>above</option>
        <option value="below" ?selected=${t.below}>below</option>
      </select>
      <input
        class="threshold-value"
        type="number"
        step="0.5"
        aria-label="Threshold"
        .value=${String(t.value)}
        @change=${t=>{let n=Number(t.target.value);Number.isFinite(n)&&e.setThreshold({value:n})}}
      />
      <span>${this.unit}</span>
      ${t.enabled?k`<span class="threshold-legend" aria-label="Share of the range">
              <span class="swatch-bar ${t.below?`below`:`above`}"></span>0–100 % of the time
            </span>`:j}
    </div>`}static{this.styles=o`
    :host {
      display: block;
      padding: 4px 12px 8px;
      font-size: 0.8125rem;
      color: var(--primary-text-color, #212121);
    }
    /* Live: a small chip in the view's top left corner, taking no height from the view. */
    :host([overlay]) {
      position: absolute;
      top: 8px;
      left: 8px;
      padding: 0 8px 0 0;
      border-radius: 18px;
      background: var(--ha-card-background, var(--card-background-color, #fff));
      opacity: 0.92;
      box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
    }
    :host([overlay]) .row {
      margin-top: 0;
      flex-wrap: nowrap;
    }
    :host([overlay]) .modes {
      border: none;
    }
    .row {
      display: flex;
      flex-wrap: wrap;
      align-items: center;
      gap: 6px 8px;
      margin-top: 4px;
    }
    .modes {
      display: inline-flex;
      border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
      border-radius: 16px;
      overflow: hidden;
    }
    .mode {
      border: none;
      padding: 4px 12px;
      min-height: 32px;
      font: inherit;
      color: var(--primary-text-color, #212121);
      background: transparent;
      cursor: pointer;
    }
    .mode[aria-pressed='true'] {
      color: var(--text-primary-color, #fff);
      background: var(--primary-color, #03a9f4);
    }
    select,
    input[type='number'],
    input[type='datetime-local'] {
      font: inherit;
      min-height: 32px;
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
    .time {
      font-variant-numeric: tabular-nums;
      color: var(--secondary-text-color, #727272);
    }
    .shown-time {
      color: var(--primary-text-color, #212121);
      font-weight: 500;
    }
    label {
      display: inline-flex;
      align-items: center;
      gap: 4px;
    }
    .swatch-bar {
      display: inline-block;
      width: 48px;
      height: 8px;
      margin-right: 4px;
      border-radius: 2px;
      background: linear-gradient(90deg, #f2f1ee, #d7301f);
    }
    .swatch-bar.below {
      background: linear-gradient(90deg, #f2f1ee, #2166ac);
    }
    .error,
    .note {
      margin: 4px 0 0;
    }
    .error {
      color: var(--error-color, #db4437);
    }
    .note {
      color: var(--secondary-text-color, #727272);
    }
  `}};q([I({attribute:!1})],J.prototype,`controller`,void 0),q([I({attribute:!1})],J.prototype,`hass`,void 0),q([I({type:Number})],J.prototype,`revision`,void 0),q([I()],J.prototype,`unit`,void 0),customElements.get(`roomcanvas-time-bar`)===void 0&&customElements.define(`roomcanvas-time-bar`,J);function Rn(e){let t={type:`roomcanvas/series`,entry_id:e.entry,start:new Date(e.range.start*1e3).toISOString(),end:new Date(e.range.end*1e3).toISOString(),resolution:e.resolution,aggregate:e.aggregate,quantities:[e.quantity]};return e.threshold!==void 0&&(t.threshold={value:e.threshold.value,quantity:e.quantity,direction:e.threshold.below?`below`:`above`}),t}function zn(e){return JSON.stringify([e.entry,e.quantity,e.range.start,e.range.end,e.resolution,e.aggregate,e.threshold?.value??null,e.threshold?.below??null])}function Bn(e){let t=e?.code,n=e?.message;switch(t){case`too_many_points`:return`This range has too many points at this interval: choose a longer interval or a shorter range.`;case`recorder_not_loaded`:return`History needs Home Assistant's recorder, which is not loaded.`;case`unknown_command`:return`This version of the RoomCanvas integration has no history: update it.`;case`invalid_request`:return`The history request was refused (${typeof n==`string`?n:`invalid`}).`;case`not_found`:case`no_entry`:return`The history could not be loaded: the RoomCanvas home was not found.`}return typeof n==`string`&&n!==``?`The history could not be loaded (${n}).`:e instanceof Error?`The history could not be loaded (${e.message}).`:`The history could not be loaded.`}var Vn=class{constructor(e=48){this.capacity=e,this.entries=new Map}get size(){return this.entries.size}has(e){return this.entries.has(zn(e))}fetch(e,t){let n=zn(t),r=this.entries.get(n);if(r!==void 0)return this.entries.delete(n),this.entries.set(n,r),r;let i=e.callWS(Rn(t));for(this.entries.set(n,i),i.catch(()=>{this.entries.get(n)===i&&this.entries.delete(n)});this.entries.size>this.capacity;){let e=this.entries.keys().next().value;if(e===void 0)break;this.entries.delete(e)}return i}clear(){this.entries.clear()}},Hn=.5,Un=class{constructor(e,t=Date.now){this.host=e,this.mode=`live`,this.preset=`24h`,this.range={start:0,end:1},this.resolution=`hour`,this.autoResolution=!0,this.aggregate=`mean`,this.time=0,this.playing=!1,this.speed=2,this.loop=!0,this.threshold={enabled:!1,value:24,below:!1},this.error=null,this.series={},this.steps=[],this.quantity=`temperature`,this.cache=new Vn,this.chunks=[],this.loaded=new Map,this.pending=new Set,this.generation=0,this.tick=e=>{if(this.frame=void 0,!this.playing)return;let t=this.lastFrameMs===void 0?0:Math.min(.25,(e-this.lastFrameMs)/1e3);this.lastFrameMs=e;let n=this.time+t*this.speed*Mt[this.resolution],r=this.latestTime();if(n>=r){if(this.loop)n=this.range.start;else{n=r,this.time=n,this.pause(),this.host.timeChanged();return}}this.time=n,this.ensureData(),this.host.timeChanged(),this.host.stateChanged(),this.host.canAnimate()&&(this.frame=requestAnimationFrame(this.tick))},this.now=t}get loading(){return this.pending.size>0}get requestsCached(){return this.cache.size}configure(e){this.speed=e.speed,this.mode===`live`&&(this.preset=e.history_range);let t=`${e.threshold??``}|${e.threshold_direction}`;t!==this.configThreshold&&(this.configThreshold=t,this.threshold={enabled:e.threshold!==void 0,value:e.threshold??this.threshold.value,below:e.threshold_direction===`below`},this.mode===`history`&&this.reload()),!e.time_bar&&this.mode===`history`&&this.setMode(`live`)}setContext(e,t,n){this.hass=e;let r=t!==this.entry||n!==this.quantity;this.entry=t,this.quantity=n,r&&this.mode===`history`&&this.reload()}values(){if(this.mode===`history`&&this.roles!==void 0)return Rt(this.series,this.roles,this.quantity,this.time)}shownTimeMs(){return this.mode===`history`?this.time*1e3:this.now()}setMode(e){e!==this.mode&&(this.pause(),this.mode=e,e===`history`?(this.preset!==`custom`&&(this.range=Pt(this.preset,this.now()/1e3)),this.time=this.latestTime(),this.reload()):(this.generation+=1,this.pending.clear(),this.error=null),this.host.timeChanged(),this.host.stateChanged())}setPreset(e){this.preset=e,e===`custom`?this.host.stateChanged():this.setRange(Pt(e,this.now()/1e3))}setRange(e){e.end>e.start?(this.range={...e},this.time=Math.min(Math.max(this.time,e.start),this.latestTime()),this.reload(),this.host.timeChanged(),this.host.stateChanged()):(this.error=`The range must end after it starts.`,this.host.stateChanged())}setResolution(e){this.autoResolution=e===`auto`,e!==`auto`&&(this.resolution=e),this.reload(),this.host.timeChanged(),this.host.stateChanged()}setAggregate(e){this.aggregate=e,this.reload(),this.host.timeChanged(),this.host.stateChanged()}setThreshold(e){this.threshold={...this.threshold,...e},this.reload(),this.host.timeChanged(),this.host.stateChanged()}setSpeed(e){this.speed=e,this.host.stateChanged()}setLoop(e){this.loop=e,this.host.stateChanged()}setTime(e){this.time=Math.min(Math.max(e,this.range.start),this.range.end),this.ensureData(),this.host.timeChanged(),this.host.stateChanged()}play(){this.mode!==`history`||this.playing||(this.time>=this.latestTime()-1&&(this.time=this.range.start),this.playing=!0,this.lastFrameMs=void 0,this.wake(),this.host.stateChanged())}pause(){this.playing&&(this.playing=!1,this.frame!==void 0&&cancelAnimationFrame(this.frame),this.frame=void 0,this.host.stateChanged())}wake(){this.playing&&this.frame===void 0&&this.host.canAnimate()&&(this.lastFrameMs=void 0,this.frame=requestAnimationFrame(this.tick))}dispose(){this.pause(),this.generation+=1,this.pending.clear()}latestTime(){return Math.min(this.range.end,this.now()/1e3-60)}reload(){this.generation+=1,this.loaded.clear(),this.pending.clear(),this.series={},this.roles=void 0,this.steps=[],this.shares=void 0,this.error=null,this.autoResolution&&(this.resolution=Nt(this.range)),this.chunks=this.threshold.enabled?[{...this.range}]:zt(this.range,this.resolution),this.ensureData()}ensureData(){if(this.mode!==`history`||this.chunks.length===0)return;let e=Bt(this.chunks,this.time),t=[e],n=this.chunks[e];if(this.playing&&n!==void 0&&(this.time-n.start)/(n.end-n.start)>=Hn){let n=e+1<this.chunks.length?e+1:this.loop?0:-1;n>=0&&t.push(n)}for(let e of t)this.fetchChunk(e)}query(e){if(this.entry!==void 0)return{entry:this.entry,quantity:this.quantity,range:e,resolution:this.resolution,aggregate:this.aggregate,...this.threshold.enabled?{threshold:{value:this.threshold.value,below:this.threshold.below}}:{}}}fetchChunk(e){let t=this.hass,n=this.chunks[e];if(t===void 0||n===void 0||this.loaded.has(e)||this.pending.has(e))return;let r=this.query(n);if(r===void 0)return;let i=this.generation;this.pending.add(e),this.cache.fetch(t,r).then(t=>{i===this.generation&&(this.pending.delete(e),this.loaded.set(e,t),this.series=Lt([...this.loaded.values()]),this.roles=t.entities,this.steps=It(this.series),t.shares!==void 0&&(this.shares=t.shares),this.host.timeChanged(),this.host.stateChanged())},t=>{i===this.generation&&(this.pending.delete(e),this.error=Bn(t),this.host.stateChanged())}),this.host.stateChanged()}},Y=[.949,.945,.933],Wn=[.843,.188,.122],Gn=[.129,.4,.675];function Kn(e,t){let n=Math.min(1,Math.max(0,e)),r=t?Gn:Wn,i=(e,t)=>e+(t-e)*n;return[i(Y[0],r[0]),i(Y[1],r[1]),i(Y[2],r[2])]}function qn(e,t,n,r=`en`){return e==null?`–`:`${new Intl.NumberFormat(r,{maximumFractionDigits:0}).format(e*100)} % ${n?`below`:`above`} ${t}`}var Jn=`outside`,X;function Yn(e,t,n,r,i){if(X?.series===e&&X.steps===r&&X.quantity===n&&X.end===i)return X.out;let a=[];for(let[e,r]of Object.entries(t.sensors)){let t=r?.[n];t!==void 0&&a.push([e,t])}let o=t.outdoor[n];o!==void 0&&a.push([Jn,o]);let s=[],c=[];for(let[e,r]of Object.entries(t.rooms)){let t=r?.[n];t!==void 0&&s.push([e,t]),r?.window!==void 0&&c.push([e,r.window])}let l=(t,n)=>{let r=e[t],i=r===void 0?-1:Ft(r,n);return i<0?null:r?.value[i]??null},u=r.map((e,t)=>{let n={};for(let[t,r]of a)n[t]=l(r,e);let o={};for(let[t,n]of s)o[t]=l(n,e);let u={};for(let[t,n]of c)u[t]=l(n,e);let d=r[t+1]??Math.max(i,e);return{length:Math.max(0,d-e),sources:n,rooms:o,windows:u}});return X={series:e,steps:r,quantity:n,end:i,out:u},u}var Xn=2440587.5,Z=Math.PI/180;function Zn(e){return(e/86400+Xn-2451545)/36525}function Q(e,t){return(e%t+t)%t}function Qn(e,t,n){let r=Zn(e),i=Q(e,86400),a=Q(280.46646+r*(36000.76983+r*3032e-7),360),o=357.52911+r*(35999.05029-1537e-7*r),s=.016708634-r*(42037e-9+1.267e-7*r),c=o*Z,l=a+(Math.sin(c)*(1.914602-r*(.004817+14e-6*r))+Math.sin(2*c)*(.019993-101e-6*r)+Math.sin(3*c)*289e-6),u=(125.04-1934.136*r)*Z,d=(l-.00569-.00478*Math.sin(u))*Z,f=(23+(26+(21.448-r*(46.815+r*(59e-5-r*.001813)))/60)/60+.00256*Math.cos(u))*Z,p=Math.asin(Math.sin(f)*Math.sin(d)),m=Math.tan(f/2)**2,h=a*Z,g=4*(m*Math.sin(2*h)-2*s*Math.sin(c)+4*s*m*Math.sin(c)*Math.cos(2*h)-.5*m*m*Math.sin(4*h)-1.25*s*s*Math.sin(2*c))/Z,_=(Q(i/60+g+4*n,1440)/4-180)*Z,v=t*Z,y=Math.sin(v)*Math.sin(p)+Math.cos(v)*Math.cos(p)*Math.cos(_);return{elevation:90-Math.acos(Math.min(1,Math.max(-1,y)))/Z,azimuth:Q(Math.atan2(Math.sin(_),Math.cos(_)*Math.sin(v)-Math.tan(p)*Math.cos(v))/Z+180,360)}}var $n=6e4,er=class{start(e){this.stop(),this.last=void 0,this.interval=setInterval(e,$n)}stop(){this.interval!==void 0&&clearInterval(this.interval),this.interval=void 0,this.last=void 0}update(e,t,n){let r=Qn(n/1e3,t.latitude,t.longitude),i=this.last;if(i!==void 0){let e=((r.azimuth-i.azimuth+540)%360-180)*Math.cos(r.elevation*Math.PI/180);if(Math.hypot(r.elevation-i.elevation,e)<.2)return!1}return this.last=r,e.setSun(r)}},tr=[.74,.74,.74],nr=[.96,.96,.96],rr=6,$=class extends F{constructor(...e){super(...e),this.sceneStatus={kind:`idle`},this.liveClient=new ft((e,t)=>{this.live=e,t&&this.reloadIfHomeChanged()},e=>{console.warn(`RoomCanvas: the live values could not be subscribed to`,e)}),this.timeRevision=0,this.savedViews=[],this.sceneGeneration=0,this.sceneKey=``,this.themeKey=``,this.surfacesShown=!1,this.onScreen=!1,this.renderPending=!1,this.hoverPoint=null,this.time=new Un({timeChanged:()=>{this.pushValues(),this.updateSun()},stateChanged:()=>{this.timeRevision+=1},canAnimate:()=>this.canDraw()}),this.sunTracker=new er,this.onSliceInput=e=>{let t=Number(e.target.value);Number.isFinite(t)&&(this.sliceHeight=t,this.scene?.setSliceHeight(t)&&this.requestRender())},this.onVisibilityChange=()=>{document.visibilityState===`visible`&&this.time.wake(),document.visibilityState===`visible`&&this.renderPending&&this.requestRender()},this.onContextLost=e=>{e.preventDefault(),this.sceneStatus.kind===`ready`&&(this.sceneStatus={kind:`context-lost`})},this.onContextRestored=()=>{this.sceneStatus.kind===`context-lost`&&(this.sceneStatus={kind:`ready`},this.scene?.contextRestored(),this.requestRender())},this.onResetView=()=>{this.closeBubble();let e=this.config?.views.find(e=>e.name===this.config?.view);(e===void 0?this.scene?.resetView():this.scene?.setView(e,!0))===!0&&this.requestRender()},this.viewHandlers={select:e=>{this.closeBubble(),this.scene?.setView(e,!0)&&this.requestRender()},save:()=>{let e=this.scene?.cameraPose;if(e===void 0||this.viewStore===void 0)return;let t=this.config?.views.map(e=>e.name)??[],n=this.viewStore.save(e.position,e.target,t);this.savedViews=this.viewStore.list(),this.showViewNotice(n===void 0?`This browser cannot keep views`:`Saved ${n.name}`)},copy:e=>{let t=en(e),n=navigator.clipboard;n===void 0?this.viewYamlText=t:n.writeText(t).then(()=>{this.showViewNotice(`Copied ${e.name} as YAML`)},()=>{this.viewYamlText=t})},remove:e=>{this.viewStore?.remove(e.name),this.savedViews=this.viewStore?.list()??[]}},this.onPointerDown=e=>{this.pointerDown={x:e.clientX,y:e.clientY,id:e.pointerId}},this.onPointerUp=e=>{let t=this.pointerDown;if(this.pointerDown=void 0,t?.id!==e.pointerId||Math.hypot(e.clientX-t.x,e.clientY-t.y)>rr)return;let n=this.scene,r=this.config?.quantity;if(n===void 0||r===void 0)return;let i=n.canvas.getBoundingClientRect(),a=e.clientX-i.left,o=e.clientY-i.top;if(this.surfacesShown){this.openBubble(a,o);return}let s=n.roomAt(a,o);if(s===null)return;let c=this.home?.rooms[s]?.[r];c!==void 0&&this.dispatchEvent(new CustomEvent(`hass-more-info`,{detail:{entityId:c},bubbles:!0,composed:!0}))},this.closeBubble=()=>{this.bubble!==void 0&&(this.bubble=void 0)},this.onBubbleDetails=()=>{let e=this.bubble?.entityId;e!==void 0&&this.dispatchEvent(new CustomEvent(`hass-more-info`,{detail:{entityId:e},bubbles:!0,composed:!0}))},this.onKeyDown=e=>{e.key===`Escape`&&this.closeBubble()},this.onDocumentPointerDown=e=>{this.bubble!==void 0&&!e.composedPath().includes(this)&&this.closeBubble()},this.onPointerMove=e=>{if(e.pointerType!==`mouse`||e.buttons!==0)return;let t=e.currentTarget.getBoundingClientRect();this.hoverPoint={x:e.clientX-t.left,y:e.clientY-t.top},this.hoverRequest??=requestAnimationFrame(()=>{this.hoverRequest=void 0,this.updateHover()})},this.onPointerLeave=()=>{this.hoverPoint=null,this.updateHover()}}setConfig(e){this.config=dn(e),this.time.configure(this.config)}get timeForTesting(){return this.time}getCardSize(){return 6}getGridOptions(){return{columns:12,rows:6,min_columns:6,min_rows:4}}static getStubConfig(){return fn()}static async getConfigElement(){return await import(`./chunks/roomcanvas-card-editor-eDjx3kDa.js`),document.createElement(`roomcanvas-card-editor`)}get sceneForTesting(){let e=this.scene;if(e===void 0)return;let t=this.sceneValues,n=this.live;return{project:t=>e.project(t),visibleFloorPoints:t=>e.visibleFloorPoints(t),get memory(){return e.memory},get frameInfo(){return e.frameInfo},values:t,get sun(){return e.sunState},timeFrames:t=>e.timeFrames(t),get volumeProgress(){return e.volumeProgress},labelLayout:()=>e.labelLayout(),labelPlaces:()=>e.allLabelPlaces,get cameraPosition(){return e.cameraPosition},orbit:t=>{e.orbit(t)&&this.requestRender()},surfaceAt:(t,n)=>e.surfaceAt(t,n),timeMotion:t=>e.timeMotion(t),valueAt:t=>e.surfaceValue(t),get live(){return n}}}connectedCallback(){super.connectedCallback(),document.addEventListener(`visibilitychange`,this.onVisibilityChange),document.addEventListener(`keydown`,this.onKeyDown),document.addEventListener(`pointerdown`,this.onDocumentPointerDown),this.sceneStatus.kind===`idle`&&this.requestUpdate()}disconnectedCallback(){super.disconnectedCallback(),document.removeEventListener(`visibilitychange`,this.onVisibilityChange),this.time.pause(),this.sunTracker.stop(),document.removeEventListener(`keydown`,this.onKeyDown),document.removeEventListener(`pointerdown`,this.onDocumentPointerDown),this.teardownScene()}updated(e){if(this.config===void 0||this.hass===void 0||!this.isConnected)return;let t=ar(this.config);if(this.sceneStatus.kind!==`idle`&&t!==this.sceneKey&&this.teardownScene(),this.sceneStatus.kind===`idle`){this.sceneKey=t,this.startScene();return}this.home!==void 0&&this.time.setContext(this.hass,this.home.entry_id,this.config.quantity),this.liveEntry!==void 0&&this.hass.connection!==this.liveConnection&&this.subscribeLive();let n=e.get(`hass`);e.has(`hass`)&&n?.themes!==this.hass.themes&&this.applyTheme();let r=e,i=e=>e===void 0?``:`${e.language} ${e.config.unit_system.temperature}`;(r.has(`live`)||r.has(`config`)||e.has(`hass`)&&i(this.hass)!==i(n))&&this.pushValues()}render(){let e=this.config,t=this.sceneStatus.kind===`ready`;return k`
      <ha-card>
        ${e?.title?k`<h1 class="title">${e.title}</h1>`:j}
        <div class="stage">
          ${t?k`<button
                  class="reset"
                  type="button"
                  title="Reset view"
                  aria-label="Reset view"
                  @click=${this.onResetView}
                >
                  <svg viewBox="0 0 24 24" aria-hidden="true">
                    <path
                      d="M12 5V1L7 6l5 5V7a6 6 0 1 1-6 6H4a8 8 0 1 0 8-8z"
                      fill="currentColor"
                    />
                  </svg>
                </button>`:j}
          ${t&&e?.mode===`slice`&&this.surfacesShown?this.renderSliceControl():j}
          ${this.time.mode===`live`?this.renderTimeBar(!0):j}
          ${t?gn(e?.views??[],this.savedViews,this.viewNotice,this.viewHandlers):j}
          ${t&&this.viewYamlText!==void 0?_n(this.viewYamlText,()=>{this.viewYamlText=void 0}):j}
          ${t&&this.bubble!==void 0?Sn(this.bubble,this.stage?.clientWidth??0,this.onBubbleDetails,this.closeBubble):j}
        </div>
        ${this.renderLegend()} ${this.time.mode===`live`?j:this.renderTimeBar(!1)}
        ${this.renderStatus()}
      </ha-card>
    `}renderSliceControl(){let e=this.sliceHeight??this.config?.slice_height??1.1;return k`<label class="slice" title="Height of the slice above the floor">
      <input
        type="range"
        min=${xt[0]}
        max=${xt[1]}
        step="0.05"
        .value=${String(e)}
        aria-label="Slice height"
        @input=${this.onSliceInput}
      />
      <span>${e.toFixed(2)} m</span>
    </label>`}volumeSettings(){let e=this.config,t=this.scaleSpec();if(e?.mode!==`volume`||t===void 0)return;let{min:n,comfort:r,max:i}=t.spec;return{transfer:Dt({transfer:e.transfer,min:n,comfort:r,max:i,threshold:e.threshold??Et(r,i),opacity:e.opacity})}}scaleSpec(){if(this.config===void 0||this.hass===void 0)return;let e=at(this.config.quantity,this.hass);return{spec:ze(this.config,this.config.quantity,e),unit:e}}renderTimeBar(e){return this.config?.time_bar!==!0||this.sceneStatus.kind!==`ready`?j:k`<roomcanvas-time-bar
      ?overlay=${e}
      .controller=${this.time}
      .hass=${this.hass}
      .revision=${this.timeRevision}
      .unit=${this.scaleSpec()?.unit??``}
    ></roomcanvas-time-bar>`}shownRoomValues(e){let t=this.time.values();return t===void 0?this.time.mode===`history`||this.config===void 0?{}:pt(this.live,e.bundle.rooms,this.config.quantity):t.rooms}renderLegend(){let e=this.config,t=this.home,n=this.scaleSpec();if(e===void 0||t===void 0||n===void 0||e.mode===`plain`||this.sceneStatus.kind!==`ready`)return j;let r=Object.values(this.shownRoomValues(t)),i=Ve(n.spec,r),a=this.hass?.language??`en`,o=n.unit===`%`?0:+!Number.isInteger(i.ticks[1]?.value??0),s=new Intl.NumberFormat(a,{maximumFractionDigits:o}),c=e.quantity===`humidity`?`Humidity`:`Temperature`;return k`<div class="legend" aria-label="${c} colour scale">
      <span class="legend-title">${c} (${n.unit})</span>
      ${i.below===null?j:k`<span class="out below" title="Below the scale"
              >◀ ${z(i.below,n.unit,a)}</span
            >`}
      <div class="legend-scale">
        <div class="legend-bar" style="background: linear-gradient(${i.gradient})"></div>
        <div class="legend-ticks">
          ${i.ticks.map(e=>k`<span style="left: ${(e.position*100).toFixed(2)}%"
                >${s.format(e.value)}</span
              >`)}
        </div>
      </div>
      ${i.above===null?j:k`<span class="out above" title="Above the scale"
              >${z(i.above,n.unit,a)} ▶</span
            >`}
    </div>`}renderStatus(){let e=this.sceneStatus;switch(e.kind){case`no-webgl2`:return k`<p class="message" role="alert">
          This browser cannot show the 3D view: WebGL2 is not available. Turn on hardware
          acceleration, or open the dashboard in a current browser.
        </p>`;case`failed`:return k`<p class="message" role="alert">
          The 3D view could not start: ${e.message}
        </p>`;case`context-lost`:return k`<p class="status">
          The graphics context was lost; waiting for the browser to restore it…
        </p>`;case`idle`:return k`<p class="status">Loading the 3D view…</p>`;case`loading`:{let t=e.total>0?e.loaded/e.total:0;return k`<div
            class="progress"
            role="progressbar"
            aria-valuemin="0"
            aria-valuemax="100"
            aria-valuenow=${Math.round(t*100)}
          >
            <div class="progress-bar" style="width: ${(t*100).toFixed(1)}%"></div>
          </div>
          <p class="status">Loading the home… ${Math.round(t*100)} %</p>`}case`ready`:return this.config!==void 0&&or.has(this.config.mode)&&!this.surfacesShown?k`<p class="status">
            ${this.config.mode===`surfaces`?`Colouring the surfaces`:`The ${this.config.mode} view`}
            needs the home's distance volumes, which its bundle does not have yet; showing the room
            means.
          </p>`:j}}async startScene(){let e=this.hass,t=this.config;if(e===void 0||t===void 0)return;if(!On()){this.sceneStatus={kind:`no-webgl2`};return}this.sceneStatus={kind:`loading`,loaded:0,total:0};let n=this.sceneGeneration,r;try{let i=import(`./chunks/home-scene-BqL59BCR.js`),a=await ct(e,t.entry);if(n!==this.sceneGeneration)return;this.liveEntry=a.entry_id,this.subscribeLive();let o=a.bundle.distance_volumes,s=or.has(t.mode)&&ot(o)?o:void 0,c=await ut(e,a,(e,t)=>{n===this.sceneGeneration&&this.sceneStatus.kind===`loading`&&(this.sceneStatus={kind:`loading`,loaded:e,total:t})},s?.images.map(e=>e.file)??[]);this.surfacesShown=s!==void 0;let{HomeScene:l}=await i;if(n!==this.sceneGeneration)return;if(r=new l,await r.load({bundle:a.bundle,model:c.model,structure:c.structure,...s===void 0?{}:{distances:{spec:s,images:c.distanceImages,power:a.idw_power,rule:a.boundaries.rule}}},{wallHeight:t.wall_height,ceiling:t.ceiling,labels:t.labels,sensors:t.sensors,field:sr(t),sliceHeight:this.sliceHeight??t.slice_height,...cr(this.volumeSettings())}),n!==this.sceneGeneration){r.dispose();return}this.home=a}catch(e){if(r?.dispose(),n!==this.sceneGeneration)return;this.sceneStatus={kind:`failed`,message:e instanceof Error?e.message:String(e)};return}this.scene=r,this.stage?.prepend(r.canvas),r.canvas.addEventListener(`webglcontextlost`,this.onContextLost),r.canvas.addEventListener(`webglcontextrestored`,this.onContextRestored),r.canvas.addEventListener(`pointerdown`,this.onPointerDown),r.canvas.addEventListener(`pointerup`,this.onPointerUp),r.canvas.addEventListener(`pointermove`,this.onPointerMove),r.canvas.addEventListener(`pointerleave`,this.onPointerLeave),r.onAsyncChange=()=>{this.requestRender()},r.enableControls(()=>{this.closeBubble(),this.requestRender()}),this.viewStore=new rn(ir(),this.home.entry_id),this.savedViews=this.viewStore.list();let i=t.views.find(e=>e.name===t.view);i!==void 0&&r.setView(i,!1),this.observeStage(),this.applyTheme(),this.sceneValues=void 0,this.pushValues(),this.sunTracker.start(()=>{this.time.mode===`live`&&(this.updateSun(),this.timeRevision+=1)}),this.updateSun(),this.sceneStatus={kind:`ready`}}async reloadIfHomeChanged(){let e=this.hass,t=this.home;if(e===void 0||t===void 0)return;let n=e=>JSON.stringify([e.files,e.boundaries,e.idw_power]);try{let r=await ct(e,this.config?.entry);this.home===t&&n(r)!==n(t)&&(this.teardownScene(),this.requestUpdate())}catch{}}subscribeLive(){let e=this.hass?.connection,t=this.liveEntry;this.liveConnection=e,e!==void 0&&t!==void 0&&this.liveClient.start(e,t)}teardownScene(){this.sceneGeneration+=1,this.intersectionObserver?.disconnect(),this.resizeObserver?.disconnect(),this.intersectionObserver=void 0,this.resizeObserver=void 0,this.frameRequest!==void 0&&cancelAnimationFrame(this.frameRequest),this.hoverRequest!==void 0&&cancelAnimationFrame(this.hoverRequest),this.frameRequest=void 0,this.hoverRequest=void 0,this.renderPending=!1,this.onScreen=!1;let e=this.scene;if(e!==void 0){let t=e.canvas;t.removeEventListener(`webglcontextlost`,this.onContextLost),t.removeEventListener(`webglcontextrestored`,this.onContextRestored),t.removeEventListener(`pointerdown`,this.onPointerDown),t.removeEventListener(`pointerup`,this.onPointerUp),t.removeEventListener(`pointermove`,this.onPointerMove),t.removeEventListener(`pointerleave`,this.onPointerLeave),t.remove(),e.dispose(),this.scene=void 0}this.sceneValues=void 0,this.sunTracker.stop(),this.surfacesShown=!1,this.bubble=void 0,this.viewYamlText=void 0,this.themeKey=``,this.home=void 0,this.liveClient.stop(),this.liveEntry=void 0,this.liveConnection=void 0,this.live=void 0,this.sceneStatus={kind:`idle`}}pushValues(){let e=this.scene,t=this.home,n=this.config,r=this.hass,i=this.scaleSpec();if(e===void 0||t===void 0||n===void 0||r===void 0||i===void 0)return;let a=this.shownRoomValues(t),o=this.time.values(),s=this.time.mode===`history`,c=s&&this.time.threshold.enabled?this.time.threshold:void 0,l=c===void 0?void 0:this.time.shares??{},u=n.mode!==`plain`,d=u&&!this.surfacesShown,f={};for(let e of t.bundle.rooms){let t=a[e.id]??null,n=t===null?tr:u?Ie(i.spec,t):null;if(f[e.id]={name:e.name,value:z(t,i.unit,r.language),colour:d||this.surfacesShown&&t!==null?n:null},l!==void 0&&c!==void 0){let t=l[e.id];f[e.id]={name:e.name,value:qn(t,z(c.value,i.unit,r.language),c.below,r.language),colour:t==null?tr:Kn(t,c.below)}}}let p={},m=s?Object.fromEntries(t.bundle.sensors.map(e=>[e.sensor,o?.sensors[e.sensor]??null])):mt(this.live,t.bundle.sensors,n.quantity);for(let[e,t]of Object.entries(m))p[e]=t===null?null:u?Ie(i.spec,t):nr;let h={rooms:f,sensors:p};if(this.surfacesShown){let e=this.time.roles;h.threshold=c===void 0||e===void 0?null:{value:c.value,below:c.below,steps:Yn(this.time.series,e,n.quantity,this.time.steps,this.time.range.end).map(e=>{let r=e.sources.outside??null,i={};for(let a of t.bundle.rooms)i[a.id]=_t(t.boundaries,a,n.quantity,e.rooms[a.id]??null,r,(e.windows[a.id]??0)>=gt);return{...e,boundaries:i,outdoor:r}}),none:Y,full:c.below?Gn:Wn}}if(this.surfacesShown&&l===void 0){let e={...m},r,a;if(s){a=o?.outdoor??null,r={};for(let e of t.bundle.rooms)r[e.id]=_t(t.boundaries,e,n.quantity,o?.rooms[e.id]??null,a,(o?.windows[e.id]??0)>=gt)}else a=this.live?.outdoor[n.quantity]?.value??null,r=ht(this.live,t.bundle.rooms,n.quantity);let c=Array.from({length:256},(e,t)=>R(Ne[i.spec.scale],t/255));h.surfaces={sources:e,boundaries:r,outdoor:a,scale:i.spec,diverging:Pe(i.spec.scale),ramp:c,power:t.idw_power}}let g=!1,_=this.volumeSettings();_!==void 0&&e.setVolumeSettings(_)&&(g=!0),e.setSliceHeight(this.sliceHeight??n.slice_height)&&(g=!0),g&&this.requestRender();let v=this.sceneValues;this.sceneValues=h;let y={};for(let[e,t]of Object.entries(f)){let n=v?.rooms[e];(n?.value!==t.value||n.name!==t.name||n.colour?.join()!==t.colour?.join())&&(y[e]=t)}let b=h.surfaces===void 0?{rooms:y,sensors:p}:{rooms:y,sensors:p,surfaces:h.surfaces};h.threshold!==void 0&&(b.threshold=h.threshold),e.update(b)&&this.requestRender(),this.refreshBubble()}observeStage(){let e=this.stage;e!==null&&(this.resizeObserver=new ResizeObserver(()=>{this.scene?.resize(e.clientWidth,e.clientHeight)&&(this.closeBubble(),this.requestRender(!0))}),this.resizeObserver.observe(e),this.intersectionObserver=new IntersectionObserver(e=>{this.onScreen=e.some(e=>e.isIntersecting),this.onScreen&&this.time.wake(),this.onScreen&&this.renderPending&&this.requestRender()}),this.intersectionObserver.observe(e))}showViewNotice(e){this.viewNotice=e,clearTimeout(this.viewNoticeTimer),this.viewNoticeTimer=window.setTimeout(()=>{this.viewNotice=void 0},2500)}openBubble(e,t){let n=this.scene?.surfacePointAt(e,t)??null;if(n===null){this.closeBubble();return}let r=this.config?.quantity??`temperature`;this.bubble={x:e,y:t,point:n.point,samplePoint:n.samplePoint,room:n.room,roomName:this.home?.bundle.rooms.find(e=>e.id===n.room)?.name??n.room,value:``,entityId:this.home?.rooms[n.room]?.[r]},this.refreshBubble()}refreshBubble(){let e=this.bubble,t=this.scaleSpec();if(e===void 0||this.scene===void 0||t===void 0)return;let n=z(this.scene.surfaceValue(e.samplePoint),t.unit,this.hass?.language??`en`);n!==e.value&&(this.bubble={...e,value:n})}updateHover(){let e=this.scene;if(e===void 0)return;let t=this.hoverPoint,n=t===null?null:e.roomAt(t.x,t.y);e.setHighlight(n)&&this.requestRender(),e.canvas.style.cursor=n===null?``:`pointer`}applyTheme(){let e=this.stage;if(this.scene===void 0||e===null)return;let t=getComputedStyle(e),n={background:t.backgroundColor,foreground:t.color},r=`${n.background}|${n.foreground}`;r!==this.themeKey&&(this.themeKey=r,this.scene.setTheme(n)&&(this.sceneValues=void 0,this.pushValues(),this.requestRender()))}canDraw(){return this.onScreen&&document.visibilityState===`visible`}updateSun(){let e=this.scene,t=this.home?.bundle.location;e!==void 0&&t!==void 0&&this.sunTracker.update(e,t,this.time.shownTimeMs())&&this.requestRender()}requestRender(e=!1){this.renderPending=!0,this.onScreen&&document.visibilityState===`visible`&&this.sceneStatus.kind!==`context-lost`&&(e?this.drawFrame():this.frameRequest??=requestAnimationFrame(()=>{this.frameRequest=void 0,this.drawFrame()}))}drawFrame(){if(this.scene===void 0||!this.renderPending)return;this.renderPending=!1;let e=this.scene.render();this.dispatchEvent(new Event(`roomcanvas-rendered`)),e&&this.requestRender()}static{this.styles=o`
    ${Cn}
    ${yn}
    /* The live chip holds the top left corner; the view chips line up under it. */
    roomcanvas-time-bar[overlay] ~ .views {
      top: 48px;
    }
    :host {
      display: block;
      height: 100%;
    }
    ha-card {
      display: flex;
      flex-direction: column;
      box-sizing: border-box;
      height: 100%;
      overflow: hidden;
      color: var(--primary-text-color, #212121);
      background: var(--ha-card-background, var(--card-background-color, #fff));
      border-radius: var(--ha-card-border-radius, 12px);
      border: var(--ha-card-border-width, 1px) solid var(--ha-card-border-color, #e0e0e0);
    }
    .title {
      margin: 0;
      padding: 12px 16px 0;
      font-size: var(--ha-card-header-font-size, 1.25rem);
      font-weight: 400;
      line-height: 1.4;
    }
    .stage {
      position: relative;
      flex: 1 1 auto;
      min-height: 200px;
      /* The scene reads these two colours back (resolved by the browser) for its backdrop. */
      background-color: var(--ha-card-background, var(--card-background-color, #fff));
      color: var(--primary-text-color, #212121);
    }
    .stage canvas {
      position: absolute;
      inset: 0;
      width: 100%;
      height: 100%;
      display: block;
      touch-action: none;
    }
    .reset,
    .save-view {
      position: absolute;
      top: 8px;
      right: 8px;
      width: 36px;
      height: 36px;
      padding: 6px;
      border: none;
      border-radius: 50%;
      color: var(--primary-text-color, #212121);
      background: var(--ha-card-background, var(--card-background-color, #fff));
      opacity: 0.85;
      box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
      cursor: pointer;
    }
    .slice {
      position: absolute;
      left: 8px;
      bottom: 8px;
      display: flex;
      align-items: center;
      gap: 6px;
      padding: 2px 8px;
      border-radius: 14px;
      font-size: 0.75rem;
      color: var(--primary-text-color, #212121);
      background: var(--ha-card-background, var(--card-background-color, #fff));
      opacity: 0.9;
      box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
    }
    .slice input {
      width: 110px;
    }
    .reset svg {
      width: 24px;
      height: 24px;
      display: block;
    }
    .legend {
      display: flex;
      align-items: center;
      gap: 8px;
      padding: 8px 16px 4px;
      font-size: 0.75rem;
      color: var(--secondary-text-color, #727272);
    }
    .legend-title {
      white-space: nowrap;
      color: var(--primary-text-color, #212121);
    }
    .legend-scale {
      position: relative;
      flex: 1 1 auto;
      min-width: 120px;
      padding-bottom: 16px;
    }
    .legend-bar {
      height: 10px;
      border-radius: 2px;
    }
    .legend-ticks span {
      position: absolute;
      top: 12px;
      transform: translateX(-50%);
      white-space: nowrap;
    }
    .out {
      white-space: nowrap;
      font-weight: 600;
      color: var(--primary-text-color, #212121);
    }
    .progress {
      height: 3px;
      margin: 8px 16px 0;
      background: var(--divider-color, rgba(0, 0, 0, 0.12));
      border-radius: 2px;
      overflow: hidden;
    }
    .progress-bar {
      height: 100%;
      background: var(--primary-color, #03a9f4);
      transition: width 0.2s;
    }
    .status,
    .message {
      margin: 0;
      padding: 8px 16px 12px;
      font-size: 0.875rem;
    }
    .status {
      color: var(--secondary-text-color, #727272);
    }
    .message {
      color: var(--error-color, #db4437);
    }
  `}};q([I({attribute:!1})],$.prototype,`hass`,void 0),q([L()],$.prototype,`config`,void 0),q([L()],$.prototype,`sceneStatus`,void 0),q([L()],$.prototype,`home`,void 0),q([L()],$.prototype,`live`,void 0),q([L()],$.prototype,`sliceHeight`,void 0),q([L()],$.prototype,`timeRevision`,void 0),q([L()],$.prototype,`bubble`,void 0),q([L()],$.prototype,`savedViews`,void 0),q([L()],$.prototype,`viewNotice`,void 0),q([L()],$.prototype,`viewYamlText`,void 0),q([je(`.stage`)],$.prototype,`stage`,void 0);function ir(){try{return window.localStorage}catch{return}}function ar(e){return JSON.stringify([sr(e),e.entry,e.wall_height,e.ceiling,e.labels,e.sensors])}var or=new Set([`surfaces`,`volume`,`slice`]);function sr(e){return e.mode===`volume`||e.mode===`slice`?e.mode:`surfaces`}function cr(e){return e===void 0?{}:{volume:e}}Tn(He,$),wn({type:He,name:Ue,description:We,preview:!0,documentationURL:Ge});export{$ as RoomCanvasCard};