/*! Includes Lit, Copyright 2017 Google LLC, BSD-3-Clause */
var e=globalThis,t=e.ShadowRoot&&(e.ShadyCSS===void 0||e.ShadyCSS.nativeShadow)&&`adoptedStyleSheets`in Document.prototype&&`replace`in CSSStyleSheet.prototype,n=Symbol(),r=new WeakMap,i=class{constructor(e,t,r){if(this._$cssResult$=!0,r!==n)throw Error("CSSResult is not constructable. Use `unsafeCSS` or `css` instead.");this.cssText=e,this.t=t}get styleSheet(){let e=this.o,n=this.t;if(t&&e===void 0){let t=n!==void 0&&n.length===1;t&&(e=r.get(n)),e===void 0&&((this.o=e=new CSSStyleSheet).replaceSync(this.cssText),t&&r.set(n,e))}return e}toString(){return this.cssText}},a=e=>new i(typeof e==`string`?e:e+``,void 0,n),o=(e,...t)=>new i(e.length===1?e[0]:t.reduce((t,n,r)=>t+(e=>{if(!0===e._$cssResult$)return e.cssText;if(typeof e==`number`)return e;throw Error(`Value passed to 'css' function must be a 'css' function result: `+e+`. Use 'unsafeCSS' to pass non-literal values, but take care to ensure page security.`)})(n)+e[r+1],e[0]),e,n),s=(n,r)=>{if(t)n.adoptedStyleSheets=r.map(e=>e instanceof CSSStyleSheet?e:e.styleSheet);else for(let t of r){let r=document.createElement(`style`),i=e.litNonce;i!==void 0&&r.setAttribute(`nonce`,i),r.textContent=t.cssText,n.appendChild(r)}},c=t?e=>e:e=>e instanceof CSSStyleSheet?(e=>{let t=``;for(let n of e.cssRules)t+=n.cssText;return a(t)})(e):e,{is:l,defineProperty:u,getOwnPropertyDescriptor:d,getOwnPropertyNames:f,getOwnPropertySymbols:p,getPrototypeOf:ee}=Object,m=globalThis,te=m.trustedTypes,ne=te?te.emptyScript:``,re=m.reactiveElementPolyfillSupport,h=(e,t)=>e,g={toAttribute(e,t){switch(t){case Boolean:e=e?ne:null;break;case Object:case Array:e=e==null?e:JSON.stringify(e)}return e},fromAttribute(e,t){let n=e;switch(t){case Boolean:n=e!==null;break;case Number:n=e===null?null:Number(e);break;case Object:case Array:try{n=JSON.parse(e)}catch{n=null}}return n}},ie=(e,t)=>!l(e,t),ae={attribute:!0,type:String,converter:g,reflect:!1,useDefault:!1,hasChanged:ie};Symbol.metadata??=Symbol(`metadata`),m.litPropertyMetadata??=new WeakMap;var _=class extends HTMLElement{static addInitializer(e){this._$Ei(),(this.l??=[]).push(e)}static get observedAttributes(){return this.finalize(),this._$Eh&&[...this._$Eh.keys()]}static createProperty(e,t=ae){if(t.state&&(t.attribute=!1),this._$Ei(),this.prototype.hasOwnProperty(e)&&((t=Object.create(t)).wrapped=!0),this.elementProperties.set(e,t),!t.noAccessor){let n=Symbol(),r=this.getPropertyDescriptor(e,n,t);r!==void 0&&u(this.prototype,e,r)}}static getPropertyDescriptor(e,t,n){let{get:r,set:i}=d(this.prototype,e)??{get(){return this[t]},set(e){this[t]=e}};return{get:r,set(t){let a=r?.call(this);i?.call(this,t),this.requestUpdate(e,a,n)},configurable:!0,enumerable:!0}}static getPropertyOptions(e){return this.elementProperties.get(e)??ae}static _$Ei(){if(this.hasOwnProperty(h(`elementProperties`)))return;let e=ee(this);e.finalize(),e.l!==void 0&&(this.l=[...e.l]),this.elementProperties=new Map(e.elementProperties)}static finalize(){if(this.hasOwnProperty(h(`finalized`)))return;if(this.finalized=!0,this._$Ei(),this.hasOwnProperty(h(`properties`))){let e=this.properties,t=[...f(e),...p(e)];for(let n of t)this.createProperty(n,e[n])}let e=this[Symbol.metadata];if(e!==null){let t=litPropertyMetadata.get(e);if(t!==void 0)for(let[e,n]of t)this.elementProperties.set(e,n)}this._$Eh=new Map;for(let[e,t]of this.elementProperties){let n=this._$Eu(e,t);n!==void 0&&this._$Eh.set(n,e)}this.elementStyles=this.finalizeStyles(this.styles)}static finalizeStyles(e){let t=[];if(Array.isArray(e)){let n=new Set(e.flat(1/0).reverse());for(let e of n)t.unshift(c(e))}else e!==void 0&&t.push(c(e));return t}static _$Eu(e,t){let n=t.attribute;return!1===n?void 0:typeof n==`string`?n:typeof e==`string`?e.toLowerCase():void 0}constructor(){super(),this._$Ep=void 0,this.isUpdatePending=!1,this.hasUpdated=!1,this._$Em=null,this._$Ev()}_$Ev(){this._$ES=new Promise(e=>this.enableUpdating=e),this._$AL=new Map,this._$E_(),this.requestUpdate(),this.constructor.l?.forEach(e=>e(this))}addController(e){(this._$EO??=new Set).add(e),this.renderRoot!==void 0&&this.isConnected&&e.hostConnected?.()}removeController(e){this._$EO?.delete(e)}_$E_(){let e=new Map,t=this.constructor.elementProperties;for(let n of t.keys())this.hasOwnProperty(n)&&(e.set(n,this[n]),delete this[n]);e.size>0&&(this._$Ep=e)}createRenderRoot(){let e=this.shadowRoot??this.attachShadow(this.constructor.shadowRootOptions);return s(e,this.constructor.elementStyles),e}connectedCallback(){this.renderRoot??=this.createRenderRoot(),this.enableUpdating(!0),this._$EO?.forEach(e=>e.hostConnected?.())}enableUpdating(e){}disconnectedCallback(){this._$EO?.forEach(e=>e.hostDisconnected?.())}attributeChangedCallback(e,t,n){this._$AK(e,n)}_$ET(e,t){let n=this.constructor.elementProperties.get(e),r=this.constructor._$Eu(e,n);if(r!==void 0&&!0===n.reflect){let i=(n.converter?.toAttribute===void 0?g:n.converter).toAttribute(t,n.type);this._$Em=e,i==null?this.removeAttribute(r):this.setAttribute(r,i),this._$Em=null}}_$AK(e,t){let n=this.constructor,r=n._$Eh.get(e);if(r!==void 0&&this._$Em!==r){let e=n.getPropertyOptions(r),i=typeof e.converter==`function`?{fromAttribute:e.converter}:e.converter?.fromAttribute===void 0?g:e.converter;this._$Em=r;let a=i.fromAttribute(t,e.type);this[r]=a??this._$Ej?.get(r)??a,this._$Em=null}}requestUpdate(e,t,n,r=!1,i){if(e!==void 0){let a=this.constructor;if(!1===r&&(i=this[e]),n??=a.getPropertyOptions(e),!((n.hasChanged??ie)(i,t)||n.useDefault&&n.reflect&&i===this._$Ej?.get(e)&&!this.hasAttribute(a._$Eu(e,n))))return;this.C(e,t,n)}!1===this.isUpdatePending&&(this._$ES=this._$EP())}C(e,t,{useDefault:n,reflect:r,wrapped:i},a){n&&!(this._$Ej??=new Map).has(e)&&(this._$Ej.set(e,a??t??this[e]),!0!==i||a!==void 0)||(this._$AL.has(e)||(this.hasUpdated||n||(t=void 0),this._$AL.set(e,t)),!0===r&&this._$Em!==e&&(this._$Eq??=new Set).add(e))}async _$EP(){this.isUpdatePending=!0;try{await this._$ES}catch(e){Promise.reject(e)}let e=this.scheduleUpdate();return e!=null&&await e,!this.isUpdatePending}scheduleUpdate(){return this.performUpdate()}performUpdate(){if(!this.isUpdatePending)return;if(!this.hasUpdated){if(this.renderRoot??=this.createRenderRoot(),this._$Ep){for(let[e,t]of this._$Ep)this[e]=t;this._$Ep=void 0}let e=this.constructor.elementProperties;if(e.size>0)for(let[t,n]of e){let{wrapped:e}=n,r=this[t];!0!==e||this._$AL.has(t)||r===void 0||this.C(t,void 0,n,r)}}let e=!1,t=this._$AL;try{e=this.shouldUpdate(t),e?(this.willUpdate(t),this._$EO?.forEach(e=>e.hostUpdate?.()),this.update(t)):this._$EM()}catch(t){throw e=!1,this._$EM(),t}e&&this._$AE(t)}willUpdate(e){}_$AE(e){this._$EO?.forEach(e=>e.hostUpdated?.()),this.hasUpdated||(this.hasUpdated=!0,this.firstUpdated(e)),this.updated(e)}_$EM(){this._$AL=new Map,this.isUpdatePending=!1}get updateComplete(){return this.getUpdateComplete()}getUpdateComplete(){return this._$ES}shouldUpdate(e){return!0}update(e){this._$Eq&&=this._$Eq.forEach(e=>this._$ET(e,this[e])),this._$EM()}updated(e){}firstUpdated(e){}};_.elementStyles=[],_.shadowRootOptions={mode:`open`},_[h(`elementProperties`)]=new Map,_[h(`finalized`)]=new Map,re?.({ReactiveElement:_}),(m.reactiveElementVersions??=[]).push(`2.1.2`);var oe=globalThis,se=e=>e,v=oe.trustedTypes,ce=v?v.createPolicy(`lit-html`,{createHTML:e=>e}):void 0,le=`$lit$`,y=`lit$${Math.random().toFixed(9).slice(2)}$`,ue=`?`+y,de=`<${ue}>`,b=document,x=()=>b.createComment(``),S=e=>e===null||typeof e!=`object`&&typeof e!=`function`,fe=Array.isArray,pe=e=>fe(e)||typeof e?.[Symbol.iterator]==`function`,me=`[ 	
\f\r]`,C=/<(?:(!--|\/[^a-zA-Z])|(\/?[a-zA-Z][^>\s]*)|(\/?$))/g,he=/-->/g,ge=/>/g,w=RegExp(`>|${me}(?:([^\\s"'>=/]+)(${me}*=${me}*(?:[^ \t\n\f\r"'\`<>=]|("|')|))|$)`,`g`),_e=/'/g,ve=/"/g,ye=/^(?:script|style|textarea|title)$/i,T=(e=>(t,...n)=>({_$litType$:e,strings:t,values:n}))(1),E=Symbol.for(`lit-noChange`),D=Symbol.for(`lit-nothing`),be=new WeakMap,O=b.createTreeWalker(b,129);function xe(e,t){if(!fe(e)||!e.hasOwnProperty(`raw`))throw Error(`invalid template strings array`);return ce===void 0?t:ce.createHTML(t)}var Se=(e,t)=>{let n=e.length-1,r=[],i,a=t===2?`<svg>`:t===3?`<math>`:``,o=C;for(let t=0;t<n;t++){let n=e[t],s,c,l=-1,u=0;for(;u<n.length&&(o.lastIndex=u,c=o.exec(n),c!==null);)u=o.lastIndex,o===C?c[1]===`!--`?o=he:c[1]===void 0?c[2]===void 0?c[3]!==void 0&&(o=w):(ye.test(c[2])&&(i=RegExp(`</`+c[2],`g`)),o=w):o=ge:o===w?c[0]===`>`?(o=i??C,l=-1):c[1]===void 0?l=-2:(l=o.lastIndex-c[2].length,s=c[1],o=c[3]===void 0?w:c[3]===`"`?ve:_e):o===ve||o===_e?o=w:o===he||o===ge?o=C:(o=w,i=void 0);let d=o===w&&e[t+1].startsWith(`/>`)?` `:``;a+=o===C?n+de:l>=0?(r.push(s),n.slice(0,l)+le+n.slice(l)+y+d):n+y+(l===-2?t:d)}return[xe(e,a+(e[n]||`<?>`)+(t===2?`</svg>`:t===3?`</math>`:``)),r]},Ce=class e{constructor({strings:t,_$litType$:n},r){let i;this.parts=[];let a=0,o=0,s=t.length-1,c=this.parts,[l,u]=Se(t,n);if(this.el=e.createElement(l,r),O.currentNode=this.el.content,n===2||n===3){let e=this.el.content.firstChild;e.replaceWith(...e.childNodes)}for(;(i=O.nextNode())!==null&&c.length<s;){if(i.nodeType===1){if(i.hasAttributes())for(let e of i.getAttributeNames())if(e.endsWith(le)){let t=u[o++],n=i.getAttribute(e).split(y),r=/([.?@])?(.*)/.exec(t);c.push({type:1,index:a,name:r[2],strings:n,ctor:r[1]===`.`?Ee:r[1]===`?`?De:r[1]===`@`?Oe:A}),i.removeAttribute(e)}else e.startsWith(y)&&(c.push({type:6,index:a}),i.removeAttribute(e));if(ye.test(i.tagName)){let e=i.textContent.split(y),t=e.length-1;if(t>0){i.textContent=v?v.emptyScript:``;for(let n=0;n<t;n++)i.append(e[n],x()),O.nextNode(),c.push({type:2,index:++a});i.append(e[t],x())}}}else if(i.nodeType===8){if(i.data===ue)c.push({type:2,index:a});else{let e=-1;for(;(e=i.data.indexOf(y,e+1))!==-1;)c.push({type:7,index:a}),e+=y.length-1}}a++}}static createElement(e,t){let n=b.createElement(`template`);return n.innerHTML=e,n}};function k(e,t,n=e,r){if(t===E)return t;let i=r===void 0?n._$Cl:n._$Co?.[r],a=S(t)?void 0:t._$litDirective$;return i?.constructor!==a&&(i?._$AO?.(!1),a===void 0?i=void 0:(i=new a(e),i._$AT(e,n,r)),r===void 0?n._$Cl=i:(n._$Co??=[])[r]=i),i!==void 0&&(t=k(e,i._$AS(e,t.values),i,r)),t}var we=class{constructor(e,t){this._$AV=[],this._$AN=void 0,this._$AD=e,this._$AM=t}get parentNode(){return this._$AM.parentNode}get _$AU(){return this._$AM._$AU}u(e){let{el:{content:t},parts:n}=this._$AD,r=(e?.creationScope??b).importNode(t,!0);O.currentNode=r;let i=O.nextNode(),a=0,o=0,s=n[0];for(;s!==void 0;){if(a===s.index){let t;s.type===2?t=new Te(i,i.nextSibling,this,e):s.type===1?t=new s.ctor(i,s.name,s.strings,this,e):s.type===6&&(t=new ke(i,this,e)),this._$AV.push(t),s=n[++o]}a!==s?.index&&(i=O.nextNode(),a++)}return O.currentNode=b,r}p(e){let t=0;for(let n of this._$AV)n!==void 0&&(n.strings===void 0?n._$AI(e[t]):(n._$AI(e,n,t),t+=n.strings.length-2)),t++}},Te=class e{get _$AU(){return this._$AM?._$AU??this._$Cv}constructor(e,t,n,r){this.type=2,this._$AH=D,this._$AN=void 0,this._$AA=e,this._$AB=t,this._$AM=n,this.options=r,this._$Cv=r?.isConnected??!0}get parentNode(){let e=this._$AA.parentNode,t=this._$AM;return t!==void 0&&e?.nodeType===11&&(e=t.parentNode),e}get startNode(){return this._$AA}get endNode(){return this._$AB}_$AI(e,t=this){e=k(this,e,t),S(e)?e===D||e==null||e===``?(this._$AH!==D&&this._$AR(),this._$AH=D):e!==this._$AH&&e!==E&&this._(e):e._$litType$===void 0?e.nodeType===void 0?pe(e)?this.k(e):this._(e):this.T(e):this.$(e)}O(e){return this._$AA.parentNode.insertBefore(e,this._$AB)}T(e){this._$AH!==e&&(this._$AR(),this._$AH=this.O(e))}_(e){this._$AH!==D&&S(this._$AH)?this._$AA.nextSibling.data=e:this.T(b.createTextNode(e)),this._$AH=e}$(e){let{values:t,_$litType$:n}=e,r=typeof n==`number`?this._$AC(e):(n.el===void 0&&(n.el=Ce.createElement(xe(n.h,n.h[0]),this.options)),n);if(this._$AH?._$AD===r)this._$AH.p(t);else{let e=new we(r,this),n=e.u(this.options);e.p(t),this.T(n),this._$AH=e}}_$AC(e){let t=be.get(e.strings);return t===void 0&&be.set(e.strings,t=new Ce(e)),t}k(t){fe(this._$AH)||(this._$AH=[],this._$AR());let n=this._$AH,r,i=0;for(let a of t)i===n.length?n.push(r=new e(this.O(x()),this.O(x()),this,this.options)):r=n[i],r._$AI(a),i++;i<n.length&&(this._$AR(r&&r._$AB.nextSibling,i),n.length=i)}_$AR(e=this._$AA.nextSibling,t){for(this._$AP?.(!1,!0,t);e!==this._$AB;){let t=se(e).nextSibling;se(e).remove(),e=t}}setConnected(e){this._$AM===void 0&&(this._$Cv=e,this._$AP?.(e))}},A=class{get tagName(){return this.element.tagName}get _$AU(){return this._$AM._$AU}constructor(e,t,n,r,i){this.type=1,this._$AH=D,this._$AN=void 0,this.element=e,this.name=t,this._$AM=r,this.options=i,n.length>2||n[0]!==``||n[1]!==``?(this._$AH=Array(n.length-1).fill(new String),this.strings=n):this._$AH=D}_$AI(e,t=this,n,r){let i=this.strings,a=!1;if(i===void 0)e=k(this,e,t,0),a=!S(e)||e!==this._$AH&&e!==E,a&&(this._$AH=e);else{let r=e,o,s;for(e=i[0],o=0;o<i.length-1;o++)s=k(this,r[n+o],t,o),s===E&&(s=this._$AH[o]),a||=!S(s)||s!==this._$AH[o],s===D?e=D:e!==D&&(e+=(s??``)+i[o+1]),this._$AH[o]=s}a&&!r&&this.j(e)}j(e){e===D?this.element.removeAttribute(this.name):this.element.setAttribute(this.name,e??``)}},Ee=class extends A{constructor(){super(...arguments),this.type=3}j(e){this.element[this.name]=e===D?void 0:e}},De=class extends A{constructor(){super(...arguments),this.type=4}j(e){this.element.toggleAttribute(this.name,!!e&&e!==D)}},Oe=class extends A{constructor(e,t,n,r,i){super(e,t,n,r,i),this.type=5}_$AI(e,t=this){if((e=k(this,e,t,0)??D)===E)return;let n=this._$AH,r=e===D&&n!==D||e.capture!==n.capture||e.once!==n.once||e.passive!==n.passive,i=e!==D&&(n===D||r);r&&this.element.removeEventListener(this.name,this,n),i&&this.element.addEventListener(this.name,this,e),this._$AH=e}handleEvent(e){typeof this._$AH==`function`?this._$AH.call(this.options?.host??this.element,e):this._$AH.handleEvent(e)}},ke=class{constructor(e,t,n){this.element=e,this.type=6,this._$AN=void 0,this._$AM=t,this.options=n}get _$AU(){return this._$AM._$AU}_$AI(e){k(this,e)}};(0,oe.litHtmlPolyfillSupport)?.(Ce,Te),(oe.litHtmlVersions??=[]).push(`3.3.3`);var Ae=(e,t,n)=>{let r=n?.renderBefore??t,i=r._$litPart$;if(i===void 0){let e=n?.renderBefore??null;r._$litPart$=i=new Te(t.insertBefore(x(),e),e,void 0,n??{})}return i._$AI(e),i},je=globalThis,j=class extends _{constructor(){super(...arguments),this.renderOptions={host:this},this._$Do=void 0}createRenderRoot(){let e=super.createRenderRoot();return this.renderOptions.renderBefore??=e.firstChild,e}update(e){let t=this.render();this.hasUpdated||(this.renderOptions.isConnected=this.isConnected),super.update(e),this._$Do=Ae(t,this.renderRoot,this.renderOptions)}connectedCallback(){super.connectedCallback(),this._$Do?.setConnected(!0)}disconnectedCallback(){super.disconnectedCallback(),this._$Do?.setConnected(!1)}render(){return E}};j._$litElement$=!0,j.finalized=!0,je.litElementHydrateSupport?.({LitElement:j}),(0,je.litElementPolyfillSupport)?.({LitElement:j}),(je.litElementVersions??=[]).push(`4.2.2`);var Me={attribute:!0,type:String,converter:g,reflect:!1,hasChanged:ie},Ne=(e=Me,t,n)=>{let{kind:r,metadata:i}=n,a=globalThis.litPropertyMetadata.get(i);if(a===void 0&&globalThis.litPropertyMetadata.set(i,a=new Map),r===`setter`&&((e=Object.create(e)).wrapped=!0),a.set(n.name,e),r===`accessor`){let{name:r}=n;return{set(n){let i=t.get.call(this);t.set.call(this,n),this.requestUpdate(r,i,e,!0,n)},init(t){return t!==void 0&&this.C(r,void 0,e,t),t}}}if(r===`setter`){let{name:r}=n;return function(n){let i=this[r];t.call(this,n),this.requestUpdate(r,i,e,!0,n)}}throw Error(`Unsupported decorator location: `+r)};function M(e){return(t,n)=>typeof n==`object`?Ne(e,t,n):((e,t,n)=>{let r=t.hasOwnProperty(n);return t.constructor.createProperty(n,e),r?Object.getOwnPropertyDescriptor(t,n):void 0})(e,t,n)}function N(e){return M({...e,state:!0,attribute:!1})}var Pe=(e,t,n)=>(n.configurable=!0,n.enumerable=!0,Reflect.decorate&&typeof t!=`object`&&Object.defineProperty(e,t,n),n);function Fe(e,t){return(n,r,i)=>{let a=t=>t.renderRoot?.querySelector(e)??null;if(t){let{get:e,set:t}=typeof r==`object`?n:i??(()=>{let e=Symbol();return{get(){return this[e]},set(t){this[e]=t}}})();return Pe(n,r,{get(){let n=e.call(this);return n===void 0&&(n=a(this),(n!==null||this.hasUpdated)&&t.call(this,n)),n}})}return Pe(n,r,{get(){return a(this)}})}}function Ie(e){let t=Number.parseInt(e.slice(1),16);return[(t>>16&255)/255,(t>>8&255)/255,(t&255)/255]}var Le={diverging:[`#2166ac`,`#4393c3`,`#92c5de`,`#d1e5f0`,`#f7f7f7`,`#fddbc7`,`#f4a582`,`#d6604d`,`#b2182b`].map(Ie),sequential:[`#440154`,`#472d7b`,`#3b528b`,`#2c728e`,`#21918c`,`#28ae80`,`#5ec962`,`#addc30`,`#fde725`].map(Ie),colorblind:[`#542788`,`#8073ac`,`#b2abd2`,`#d8daeb`,`#f7f7f7`,`#fee0b6`,`#fdb863`,`#e08214`,`#b35806`].map(Ie)};function P(e){return e!==`sequential`}function F(e,t){let n=Math.min(1,Math.max(0,t))*(e.length-1),r=Math.min(e.length-2,Math.floor(n)),i=n-r,a=e[r]??[0,0,0],o=e[r+1]??a;return[a[0]+(o[0]-a[0])*i,a[1]+(o[1]-a[1])*i,a[2]+(o[2]-a[2])*i]}function Re(e,t){let n;return n=P(e.scale)?t<=e.comfort?.5*((t-e.min)/(e.comfort-e.min)):.5+.5*((t-e.comfort)/(e.max-e.comfort)):(t-e.min)/(e.max-e.min),n=Math.min(1,Math.max(0,n)),e.discrete&&(n=(Math.min(e.steps-1,Math.floor(n*e.steps))+.5)/e.steps),n}function ze(e,t){return F(Le[e.scale],Re(e,t))}function Be(e,t){return P(e.scale)?t<=.5?e.min+(e.comfort-e.min)*(t/.5):e.comfort+(e.max-e.comfort)*((t-.5)/.5):e.min+(e.max-e.min)*t}function Ve(e,t){return e===`humidity`?{min:20,max:80,comfort:50}:t===`°F`?{min:61,max:79,comfort:70}:{min:16,max:26,comfort:21}}function He(e,t){return e===`humidity`?65:t===`°F`?75:24}function I(e){let t=e=>Math.round(Math.min(1,Math.max(0,e))*255);return`rgb(${t(e[0])}, ${t(e[1])}, ${t(e[2])})`}var Ue=[1,2,2.5,5],We=7;function Ge(e){let t=e.max-e.min;if(!(t>0)||!Number.isFinite(t))return[e.min];let n=P(e.scale)&&Number.isInteger(e.comfort*2)?e.comfort:0,r=Math.floor(Math.log10(t/We))-1;for(;;){for(let t of Ue){let i=t*10**r,a=Math.ceil((e.min-n)/i-1e-9),o=Math.floor((e.max-n)/i+1e-9);if(o-a+1<=We)return Array.from({length:o-a+1},(e,t)=>Number((n+(a+t)*i).toFixed(9)))}r+=1}}function Ke(e,t){let n=Le[e.scale],r=[];if(e.discrete)for(let t=0;t<e.steps;t+=1){let i=I(F(n,(t+.5)/e.steps)),a=(t/e.steps*100).toFixed(2),o=((t+1)/e.steps*100).toFixed(2);r.push(`${i} ${a}%`,`${i} ${o}%`)}else for(let e=0;e<=16;e+=1)r.push(`${I(F(n,e/16))} ${(e/16*100).toFixed(2)}%`);let i=e.discrete?Array.from({length:e.steps+1},(t,n)=>{let r=n/e.steps;return{value:Be(e,r),position:r}}):Ge(e).map(t=>({value:t,position:Re(e,t)})),a=null,o=null;for(let n of t)n!==null&&(n<e.min&&(a===null||n<a)&&(a=n),n>e.max&&(o===null||n>o)&&(o=n));return{gradient:`to right, ${r.join(`, `)}`,ticks:i,below:a,above:o}}function qe(e,t){return e===`humidity`?{tick:5,minHalfWidth:10}:t===`°F`?{tick:2,minHalfWidth:4}:{tick:1,minHalfWidth:2}}var Je=.5;function Ye(e,t,n){let r=e/t,i=n?Math.ceil(r-1e-9):Math.floor(r+1e-9);return Number((i*t).toFixed(9))}function Xe(e,t,n,r,i){let a=r?1:-1,o=Ye(e+a*Math.max(a*(t-e),n.minHalfWidth),n.tick,r);if(i===void 0||a*(o-i)>=0)return o;let s=Ye(t+a*Je*n.tick,n.tick,r),c=r?Math.max(o,s):Math.min(o,s);return a*(c-i)<0?c:i}function Ze(e,t,n,r,i){let a=Ve(t,n),o=a.max-a.min,s=r.min===void 0?r.max===void 0?`auto`:`fixed_max`:r.max===void 0?`fixed_min`:`fixed`,c=r.comfort??a.comfort,l=1/0,u=-1/0;for(let t of e)t!==null&&Number.isFinite(t)&&(l=Math.min(l,t),u=Math.max(u,t));let d=i?.kind===s?i:void 0,f,p;if(l>u)f=r.min??d?.min??c-(a.comfort-a.min),p=r.max??d?.max??c+(a.max-a.comfort);else{let e=qe(t,n);if(s===`auto`){let e=Math.max(c-l,u-c,0);l=c-e,u=c+e}f=r.min??Xe(c,l,e,!1,d?.min),p=r.max??Xe(c,u,e,!0,d?.max)}return f<p||(r.min===void 0?f=p-o:p=f+o),c>f&&c<p||(c=(f+p)/2),{min:f,max:p,comfort:c,kind:s}}function Qe(e,t){return{scale:e.scale,min:t.min,max:t.max,comfort:t.comfort,steps:e.steps,discrete:e.discrete}}var $e=`roomcanvas-card`,et=`RoomCanvas`,tt=`https://github.com/roomcanvas/roomcanvas#readme`,nt=[`rooms`,`surfaces`,`volume`,`slice`,`plain`],rt=[`temperature`,`humidity`],it=[`diverging`,`sequential`,`colorblind`],at=[`hidden`,`faded`,`shown`],ot={config:{error:`RoomCanvas card: {message}`,not_mapping:`the configuration must be a mapping of keys to values.`,unknown_key:`unknown key {keys}; allowed keys are {allowed}.`,unknown_keys:`unknown keys {keys}; allowed keys are {allowed}.`,type_required:`'type' is required (use '{type}').`,non_empty_string:`'{key}' must be a non-empty string.`,one_of:`'{key}' must be one of {allowed} (got {value}).`,number:`'{key}' must be a number (got {value}).`,whole_number:`'{key}' must be a whole number (got {value}).`,between:`'{key}' must be between {min} and {max} (got {value}).`,boolean:`'{key}' must be true or false (got {value}).`,speed:`'{key}' must be a number of steps per second between {min} and {max} (got {value}).`,min_below_max:`'min' ({min}) must be below 'max' ({max}).`,comfort_between:`'comfort' ({comfort}) must lie between 'min' and 'max'.`,views:{not_list:`'views' must be a list of views, each with 'name', 'position' and 'target' (got {value}).`,too_many:`'views' may hold at most {max} views (got {count}).`,not_mapping:`'{where}' must be a mapping with 'name', 'position' and 'target' (got {value}).`,unknown_key:`'{where}' has unknown key {keys}; allowed keys are {allowed}.`,unknown_keys:`'{where}' has unknown keys {keys}; allowed keys are {allowed}.`,repeated_name:`'{where}.name' repeats the view name '{name}'.`,point:`'{where}' must be a list of three numbers [x, y, z] in metres (got {value}).`,same_point:`'{where}': 'position' and 'target' must not be the same point.`},view:{not_name:`'view' must be the name of one of 'views' (got {value}).`,no_views:`'view' must be the name of one of 'views', but there are no views (got {value}).`,unknown:`'view' must be the name of one of 'views' ({names}) (got {value}).`}},option:{title:`Title`,entry:`RoomCanvas home`,mode:`Colouring`,quantity:`Quantity`,scale:`Colour scale`,discrete:`Discrete steps`,min:`Scale minimum (empty: automatic)`,max:`Scale maximum (empty: automatic)`,comfort:`Comfort value (white)`,steps:`Steps`,wall_height:`Wall height`,ceiling:`Ceilings`,labels:`Room labels`,sensors:`Sensor markers`,transfer:`Volume opacity`,opacity:`Volume density (opacity of 1 m of air)`,slice_height:`Slice height`,time_bar:`Time bar (history and playback)`,history_range:`History range`,speed:`Playback speed (steps per second)`,threshold:`Threshold (threshold view and volume threshold; empty for off)`,threshold_direction:`Threshold view: time above or below`},choice:{mode:{rooms:`Room means`,surfaces:`Surfaces (interpolated)`,volume:`Volume (the rooms' air)`,slice:`Slice (a horizontal plane)`,plain:`None (the model only)`},quantity:{temperature:`Temperature`,humidity:`Humidity`},scale:{diverging:`Diverging (blue, white, red)`,sequential:`Sequential (viridis)`,colorblind:`Colour-blind safe (purple, white, orange)`},ceiling:{hidden:`Hidden`,faded:`Faded`,shown:`Shown`},transfer:{extremes:`Highlight extremes`,fog:`Uniform fog`,threshold:`Only above the threshold`},history_range:{"24h":`Last 24 hours`,"7d":`Last 7 days`,"30d":`Last 30 days`,"365d":`Last year`},threshold_direction:{above:`Above`,below:`Below`}},editor:{unknown_home:`{entry} (no such home is set up)`},card:{picker:{description:`Your home in 3D, coloured by its temperature or humidity.`},status:{no_webgl2:`This browser cannot show the 3D view: WebGL2 is not available. Turn on hardware acceleration, or open the dashboard in a current browser.`,failed:`The 3D view could not start: {message}`,choose_home:{title:`There are {count} RoomCanvas homes. Which one should this card show?`,how:`Choose it under “RoomCanvas home” in the card's editor (Edit card), or set 'entry' in the card's YAML to its id.`},context_lost:`The graphics context was lost; waiting for the browser to restore it…`,starting:`Loading the 3D view…`,loading:`Loading the home… {percent} %`,fallback:{surfaces:`Colouring the surfaces needs the home's distance volumes, which its bundle does not have yet; showing the room means.`,volume:`The volume view needs the home's distance volumes, which its bundle does not have yet; showing the room means.`,slice:`The slice view needs the home's distance volumes, which its bundle does not have yet; showing the room means.`}},legend:{scale:`{quantity} colour scale`,below:`Below the scale`,above:`Above the scale`,range:{auto:`auto {min}–{max} {unit}`,fixed:`fixed {min}–{max} {unit}`,fixed_min:`fixed {min} – auto {max} {unit}`,fixed_max:`auto {min} – fixed {max} {unit}`},range_auto_title:`The range follows the indoor values around comfort; set min and max to fix it.`,range_set_title:`Set by the card's min and max; an end left unset follows the indoor values.`,share_above:`Share of the time above {value}`,share_below:`Share of the time below {value}`,share_range:`0–100 %`},stage:{reset:`Reset view`,slice:`Slice height`,slice_title:`Height of the slice above the floor`},bubble:{label:`Value at this point`,details:`Details`,close:`Close`},views:{toolbar:`Camera views`,copy_title:`Copy as YAML for the card's views`,copy:`Copy {name} as YAML`,delete_title:`Delete this view`,delete:`Delete {name}`,save:`Save this view`,yaml:`View as YAML`,close:`Close`,saved:`Saved {name}`,copied:`Copied {name} as YAML`,not_kept:`This browser cannot keep views`},time:{modes:`Time`,live:`Live`,history:`History`,range:`Range`,custom:`Custom…`,interval:`Interval`,resolution:{"5minute":`5 minutes`,hour:`Hour`,day:`Day`,week:`Week`,month:`Month`},auto:{"5minute":`Auto (5 minutes)`,hour:`Auto (hour)`,day:`Auto (day)`,week:`Auto (week)`,month:`Auto (month)`},aggregate:`Aggregate`,aggregates:{mean:`Mean`,min:`Minimum`,max:`Maximum`},loading:`Loading the history…`,from:`From`,to:`to`,play:`Play`,pause:`Pause`,shown_time:`Shown time`,speed:`Speed (steps per second)`,loop:`Loop`,threshold_toggle:`Time`,direction:`Above or below`,above:`above`,below:`below`,threshold:`Threshold`,error:{range_order:`The range must end after it starts.`,too_many_points:`This range has too many points at this interval: choose a longer interval or a shorter range.`,no_recorder:`History needs Home Assistant's recorder, which is not loaded.`,no_history:`This version of the RoomCanvas integration has no history: update it.`,refused:`The history request was refused ({message}).`,refused_invalid:`invalid`,not_found:`The history could not be loaded: the RoomCanvas home was not found.`,failed_because:`The history could not be loaded ({message}).`,failed:`The history could not be loaded.`}}},home_error:{ambiguous_entry:`there are several RoomCanvas homes; set 'entry' in the card's configuration to the one to show.`,no_home:`no RoomCanvas home is set up yet: add the RoomCanvas integration first.`,no_entry:`there is no RoomCanvas home with entry id '{entry}'.`,not_loaded:`the RoomCanvas integration is not loaded (or too old for this card); restart Home Assistant after installing it.`,failed_because:`the home could not be loaded ({message}).`,failed:`the home could not be loaded.`}},st={de:()=>import(`./de-YzO7ZKwc.js`)},ct=[`en`,...Object.keys(st)],L=new Map([[`en`,ot]]),lt=new Map;function ut(){return typeof document>`u`?``:document.documentElement.lang}function R(e){let t=(e===void 0?ut():typeof e==`string`?e:e.locale?.language??e.language??``).toLowerCase();return[t,t.split(`-`)[0]??t].find(e=>ct.includes(e))??`en`}function dt(e,t){let n=e;for(let e of t.split(`.`)){if(n===void 0||typeof n==`string`)return;n=n[e]}return typeof n==`string`?n:void 0}function ft(e,t){return t===void 0?e:e.replace(/\{(\w+)\}/g,(e,n)=>{let r=t[n];return r===void 0?e:String(r)})}function pt(e,t,n){return ft(dt(e,t)??dt(ot,t)??t,n)}function z(e,t,n){return pt(L.get(R(e)),t,n)}function mt(e){return(t,n)=>z(e,t,n)}function ht(e){return L.has(R(e))}function B(e){let t=R(e),n=st[t];if(n===void 0||L.has(t))return Promise.resolve();let r=lt.get(t);return r===void 0&&(r=n().then(e=>{L.set(t,e.default)},()=>{lt.delete(t)}),lt.set(t,r)),r}B(void 0);function gt(e){let t=e?.homes;if(!Array.isArray(t))throw Error(`the integration sent no list of homes.`);return t.flatMap(e=>{let{entry_id:t,title:n}=e??{};return typeof t!=`string`||t===``?[]:[{entry_id:t,title:typeof n==`string`&&n!==``?n:t}]})}var _t=class extends Error{constructor(e,t){super(t),this.homes=e,this.name=`HomeChoiceError`}},vt=`roomcanvas-bundle`;function yt(e){let t=e;if(typeof t!=`object`||!t||typeof t.bundle!=`object`)throw Error(`the integration sent no home bundle.`);let n=t.bundle;if(n.format!==`roomcanvas-bundle`||n.version!==1)throw Error(`the home bundle has format ${JSON.stringify(n.format)} version ${JSON.stringify(n.version)}; this card reads ${vt} version 1. Update the card or rebuild the bundle.`);for(let e of[`model.glb`,`structure.gltf`])if(typeof t.files?.[e]!=`string`)throw Error(`the home has no ${e}.`);return t}function bt(e,t,n){let r=e?.code,i=e?.message,a=mt(n);return r===`ambiguous_entry`?a(`home_error.ambiguous_entry`):r===`not_found`&&t!==void 0?a(`home_error.no_entry`,{entry:t}):r===`no_entry`?t===void 0?a(`home_error.no_home`):a(`home_error.no_entry`,{entry:t}):r===`unknown_command`?a(`home_error.not_loaded`):typeof i==`string`&&i!==``?a(`home_error.failed_because`,{message:i}):e instanceof Error?a(`home_error.failed_because`,{message:e.message}):a(`home_error.failed`)}function xt(e,t){return e===`humidity`?`%`:t.config.unit_system.temperature===`°F`?`°F`:`°C`}function V(e,t,n,r){let i=Math.abs(e)<.5*10**-r?0:e;return new Intl.NumberFormat(t,{minimumFractionDigits:n,maximumFractionDigits:r}).format(i)}function H(e,t,n=`en`){if(e===null)return`–`;let r=t===`%`?0:1,i=V(e,n,r,r);return t===`%`?`${i} %`:`${i} ${t}`}function St(e){let t=e;return typeof t==`object`&&!!t&&t.format===`roomcanvas-distance-atlas`&&t.version===1&&(t.encoding===`x-delta-u16`||t.encoding===`lorenzo-mean-2bit`&&typeof t.mask?.image==`string`&&typeof t.stream_width==`number`)&&t.grid?.axis_order===`zyx`&&t.tiles?.slice_axis===`z`}function Ct(e){return(t,n)=>{throw Error(z(e,`config.error`,{message:z(e,t,n)}))}}var U=e=>e.map(e=>`'${e}'`).join(`, `);function wt(e){return typeof e==`object`&&!!e&&!Array.isArray(e)}var Tt=[`extremes`,`fog`,`threshold`],Et=`extremes`,Dt=.8,Ot=[.02,.95],kt=1.1,At=[.05,3],jt={extremes:0,fog:1,threshold:2},Mt=.2,Nt=.5;function Pt(e){return-Math.log1p(-Math.min(.999,Math.max(0,e)))+0}function Ft(e,t){return(e+t)/2}function It(e){let t=Pt(e.opacity)*(e.transfer===`fog`?Nt:1);return[jt[e.transfer],e.threshold,t,Mt]}var Lt=[.5,1,2,4,8,16],Rt=[.1,60],zt=[`above`,`below`],Bt=[`24h`,`7d`,`30d`,`365d`],Vt={"24h":86400,"7d":604800,"30d":2592e3,"365d":31536e3},Ht=[`5minute`,`hour`,`day`,`week`,`month`],Ut=[`mean`,`min`,`max`],Wt={"5minute":300,hour:3600,day:86400,week:604800,month:2630016};function Gt(e){let t=e.end-e.start;return t<=3024e3?`hour`:t<=3456e4?`day`:t<=158112e3?`week`:`month`}function Kt(e,t){let n=Math.ceil(t/3600)*3600;return{start:n-Vt[e],end:n}}function qt(e,t){let n=0,r=e.start.length-1;for(;n<=r;){let i=n+r>>1;if(t<(e.start[i]??0))r=i-1;else if(t>=(e.end[i]??0))n=i+1;else return i}return-1}function W(e,t){if(e===void 0)return null;let n=qt(e,t);if(n<0)return null;let r=e.start[n]??0,i=e.end[n]??0,a=e.value[n]??0,o=(r+i)/2,s=t<o?n-1:n+1,c=t<o?e.end[s]===r:e.start[s]===i;if(s<0||s>=e.start.length||!c)return a;let l=((e.start[s]??0)+(e.end[s]??0))/2,u=e.value[s]??a,d=(t-o)/(l-o);return a+(u-a)*d}function Jt(e){let t=new Set;for(let n of Object.values(e))if(n!==void 0)for(let e of n.start)t.add(e);return[...t].sort((e,t)=>e-t)}function Yt(e){let t=new Map;for(let n of e)for(let[e,r]of Object.entries(n.series)){if(r===void 0)continue;let n=t.get(e)??[];r.start.forEach((e,t)=>n.push([e,r.end[t]??e,r.value[t]??0])),t.set(e,n)}let n={};for(let[e,r]of t){r.sort((e,t)=>e[0]-t[0]);let t=r.filter((e,t)=>t===0||e[0]!==r[t-1]?.[0]);n[e]={start:t.map(e=>e[0]),end:t.map(e=>e[1]),value:t.map(e=>e[2])}}return n}function Xt(e,t,n,r){let i={},a={};for(let[o,s]of Object.entries(t.rooms)){let t=s?.[n];i[o]=t===void 0?null:W(e[t],r);let c=s?.window;c!==void 0&&(a[o]=W(e[c],r))}let o={};for(let[i,a]of Object.entries(t.sensors)){let t=a?.[n];o[i]=t===void 0?null:W(e[t],r)}let s=t.outdoor[n];return{rooms:i,windows:a,sensors:o,outdoor:s===void 0?null:W(e[s],r)}}function Zt(e,t){let n=t===`hour`?604800:t===`5minute`?86400:1/0;if(!Number.isFinite(n))return[{...e}];let r=[];for(let t=Math.floor(e.start/n)*n;t<e.end;t+=n)r.push({start:Math.max(e.start,t),end:Math.min(e.end,t+n)});return r}function Qt(e,t){let n=e.findIndex(e=>t>=e.start&&t<e.end);return n>=0?n:t<(e[0]?.start??0)?0:e.length-1}var G={title:{kind:`text`},entry:{kind:`entry`,integration:`roomcanvas`},mode:{kind:`choice`,values:nt,default:`rooms`},quantity:{kind:`choice`,values:rt,default:`temperature`},scale:{kind:`choice`,values:it,default:`diverging`,group:`scale`},discrete:{kind:`boolean`,default:!1,group:`scale`},min:{kind:`number`,step:.5,group:`scale`},max:{kind:`number`,step:.5,group:`scale`},comfort:{kind:`number`,step:.5,group:`scale`},steps:{kind:`number`,default:9,range:[2,20],integer:!0,step:1,group:`scale`},wall_height:{kind:`number`,default:1.4,range:[.3,6],step:.05,slider:!0,unit:`m`,group:`model`},ceiling:{kind:`choice`,values:at,default:`hidden`,group:`model`},labels:{kind:`boolean`,default:!0,group:`model`},sensors:{kind:`boolean`,default:!0,group:`model`},transfer:{kind:`choice`,values:Tt,default:Et,group:`volume_and_time`},opacity:{kind:`number`,default:Dt,range:Ot,step:.01,slider:!0,group:`volume_and_time`},slice_height:{kind:`number`,default:kt,range:At,step:.05,slider:!0,unit:`m`,group:`volume_and_time`},time_bar:{kind:`boolean`,default:!0,group:`volume_and_time`},history_range:{kind:`choice`,values:Bt,default:`24h`,group:`volume_and_time`},speed:{kind:`number`,default:2,range:Rt,step:.1,error:`config.speed`,group:`volume_and_time`},threshold:{kind:`number`,step:.5,group:`volume_and_time`},threshold_direction:{kind:`choice`,values:zt,default:`above`,group:`volume_and_time`}},$t=[`name`,`position`,`target`];function en(e,t,n){return Array.isArray(e)&&e.length===3&&e.every(e=>typeof e==`number`&&Number.isFinite(e))||n(`config.views.point`,{where:t,value:JSON.stringify(e)}),[e[0],e[1],e[2]]}function tn(e,t,n,r){wt(e)||r(`config.views.not_mapping`,{where:t,value:JSON.stringify(e)});let i=Object.keys(e).filter(e=>!$t.includes(e));i.length>0&&r(i.length>1?`config.views.unknown_keys`:`config.views.unknown_key`,{where:t,keys:U(i),allowed:U($t)});let a=e.name;(typeof a!=`string`||a.trim()===``)&&r(`config.non_empty_string`,{key:`${t}.name`}),n.has(a)&&r(`config.views.repeated_name`,{where:t,name:a}),n.add(a);let o=en(e.position,`${t}.position`,r),s=en(e.target,`${t}.target`,r);return Math.hypot(o[0]-s[0],o[1]-s[1],o[2]-s[2])<.01&&r(`config.views.same_point`,{where:t}),{name:a,position:o,target:s}}function nn(e,t){let n=Ct(t);if(e===void 0)return[];Array.isArray(e)||n(`config.views.not_list`,{value:JSON.stringify(e)}),e.length>20&&n(`config.views.too_many`,{max:20,count:e.length});let r=new Set;return e.map((e,t)=>tn(e,`views[${t}]`,r,n))}function rn(e,t,n){let r=Ct(n);if(e===void 0)return;let i=JSON.stringify(e);return(typeof e!=`string`||e.trim()===``)&&r(`config.view.not_name`,{value:i}),t.some(t=>t.name===e)||(t.length===0&&r(`config.view.no_views`,{value:i}),r(`config.view.unknown`,{names:U(t.map(e=>e.name)),value:i})),e}var an=`custom:${$e}`,on=[`type`,...Object.keys(G),`views`,`view`],sn=[`grid_options`,`layout_options`,`view_layout`,`visibility`];function cn(e,t,n,r){let i=JSON.stringify(n),a=t.range,o=typeof n==`number`&&Number.isFinite(n),s=o&&(a===void 0||n>=a[0]&&n<=a[1]);return t.error!==void 0&&!s&&r(t.error,{key:e,min:a?.[0]??``,max:a?.[1]??``,value:i}),(!o||t.integer===!0&&!Number.isInteger(n))&&r(t.integer===!0?`config.whole_number`:`config.number`,{key:e,value:i}),!s&&a!==void 0&&r(`config.between`,{key:e,min:a[0],max:a[1],value:i}),n}function ln(e,t,n,r){if(n===void 0)return`default`in t?t.default:void 0;switch(t.kind){case`text`:case`entry`:return(typeof n!=`string`||n.trim()===``)&&r(`config.non_empty_string`,{key:e}),n;case`choice`:return t.values.some(e=>e===n)||r(`config.one_of`,{key:e,allowed:U(t.values),value:JSON.stringify(n)}),n;case`boolean`:return typeof n!=`boolean`&&r(`config.boolean`,{key:e,value:JSON.stringify(n)}),n;case`number`:return cn(e,t,n,r)}}function un(e,t){let{min:n,max:r,comfort:i}=e;n!==void 0&&r!==void 0&&!(n<r)&&t(`config.min_below_max`,{min:n,max:r}),i!==void 0&&(n!==void 0&&i<=n||r!==void 0&&i>=r)&&t(`config.comfort_between`,{comfort:i})}function dn(e,t){let n=Ct(t);wt(e)||n(`config.not_mapping`);let r=Object.keys(e).filter(e=>!on.includes(e)&&!sn.includes(e));r.length>0&&n(r.length>1?`config.unknown_keys`:`config.unknown_key`,{keys:U(r),allowed:U(on)});let i=e.type;(typeof i!=`string`||i===``)&&n(`config.type_required`,{type:an});let a=Object.fromEntries(Object.entries(G).map(([t,r])=>[t,ln(t,r,e[t],n)]));un(a,n);let o=nn(e.views,t),s=rn(e.view,o,t);return{type:i,...a,views:o,view:s}}function fn(){return{type:an}}function pn(e,t){let n=rt.find(t=>t===e.quantity)??G.quantity.default,r=t=>{let n=e[t];return typeof n==`number`&&Number.isFinite(n)?n:void 0},{comfort:i}=Ze([],n,xt(n,{config:{unit_system:{temperature:t??``}}}),{min:r(`min`),max:r(`max`),comfort:r(`comfort`)});return{comfort:i}}var K=new Map,mn=4;async function hn(e){return gt(await e.callWS({type:`roomcanvas/homes`}))}async function gn(e,t){let n;try{n=await e.callWS(t===void 0?{type:`roomcanvas/home`}:{type:`roomcanvas/home`,entry_id:t})}catch(n){let r=bt(n,t,e);if(n?.code===`ambiguous_entry`){let t=await hn(e).catch(()=>[]);if(t.length>1)throw new _t(t,r)}throw Error(r,{cause:n})}return yt(n)}async function _n(e,t,n,r){let i=K.get(n);if(i!==void 0)return r(i.byteLength),i;let a;try{a=await e.fetchWithAuth(n)}catch(e){throw Error(`${t} could not be fetched (${e instanceof Error?e.message:String(e)}).`,{cause:e})}if(!a.ok)throw Error(`${t} could not be fetched (HTTP ${a.status}).`);let o;if(a.body===null)o=await a.arrayBuffer(),r(o.byteLength);else{let e=a.body.getReader(),t=[],n=0;for(;;){let{done:i,value:a}=await e.read();if(i)break;t.push(a),n+=a.byteLength,r(a.byteLength)}let i=new Uint8Array(n),s=0;for(let e of t)i.set(e,s),s+=e.byteLength;o=i.buffer}return K.size>=mn&&K.clear(),K.set(n,o),o}async function vn(e,t,n,r=[]){let i=[`model.glb`,`structure.gltf`,...r],a=i.reduce((e,n)=>e+(t.bundle.files[n]?.size??0),0),o=0;n(0,a);let s=e=>{o+=e,n(Math.min(o,a),a)},[c,l,...u]=await Promise.all(i.map(n=>{let r=t.files[n];if(r===void 0)throw Error(`the home has no ${n}.`);return _n(e,n,r,s)}));if(c===void 0||l===void 0)throw Error(`the home has no model.`);let d={};return r.forEach((e,t)=>{let n=u[t];n!==void 0&&(d[e]=n)}),{home:t,model:c,structure:l,distanceImages:d}}async function yn(){let{createEditor:e}=await import(`./roomcanvas-card-editor-BSIDxvjp.js`);return e({options:G,localize:z,loadTranslations:B,homes:hn,scaleDefaults:pn})}var bn=class{constructor(e,t){this.host=e,this.source=t,this.t=(e,t)=>z(this.source(),e,t),e.addController(this)}hostUpdate(){let e=R(this.source());e!==this.language&&(this.language=e,ht(e)||B(e).then(()=>{this.language===e&&ht(e)&&this.host.requestUpdate()}))}},xn=12,Sn=[`above`,`below`,`right`,`left`];function Cn(e,t,n){let r=xn,i=(e,t,n)=>Math.min(Math.max(e,t),Math.max(t,n-t));if(t===`above`||t===`below`){let a=i(e.x,75,n.width),o=t===`above`?e.y-r-96:e.y+r;return{left:a,top:e.y,box:{left:a-75,right:a+75,top:o,bottom:o+96}}}let a=i(e.y,48,n.height),o=t===`right`?e.x+r:e.x-r-150;return{left:e.x,top:a,box:{left:o,right:o+150,top:a-48,bottom:a+48}}}var wn=(e,t)=>e.left<t.right&&t.left<e.right&&e.top<t.bottom&&t.top<e.bottom;function Tn(e,t,n,r){let i=Sn.map((i,a)=>{let{left:o,top:s,box:c}=Cn(e,i,t);return{side:i,left:o,top:s,order:a,fits:c.left>=0&&c.top>=0&&c.right<=t.width&&c.bottom<=t.height,coversOwn:n!==void 0&&wn(c,n),covered:r.filter(e=>wn(c,e)).length}}),a=e=>(e.coversOwn?1e3:0)+(e.fits?0:100)+e.covered*10+e.order,o=i.reduce((e,t)=>a(t)<a(e)?t:e);return{side:o.side,left:o.left,top:o.top,hidesChip:o.coversOwn}}function En(e,t,n,r,i){let a=e.placement??(()=>{let{left:n,top:r}=Cn(e,`above`,{width:t,height:1/0});return{side:`above`,left:n,top:r,hidesChip:!1}})();return T`<div
      class="point-marker"
      style="left: ${e.x.toFixed(1)}px; top: ${e.y.toFixed(1)}px"
    ></div>
    <div
      class="point-bubble ${a.side}"
      role="dialog"
      aria-label=${i(`card.bubble.label`)}
      style="left: ${a.left.toFixed(1)}px; top: ${a.top.toFixed(1)}px"
      @pointerdown=${e=>{e.stopPropagation()}}
    >
      <div class="point-value">${e.value}</div>
      <div class="point-room">${e.roomName}</div>
      <div class="point-actions">
        ${e.entityId===void 0?null:T`<button type="button" class="point-details" @click=${n}>
                ${i(`card.bubble.details`)}
              </button>`}
        <button
          type="button"
          class="point-close"
          aria-label=${i(`card.bubble.close`)}
          @click=${r}
        >
          ×
        </button>
      </div>
    </div>`}var Dn=o`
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
    box-sizing: border-box;
    box-shadow: 0 2px 8px rgba(0, 0, 0, 0.3);
    font-size: 0.8125rem;
    line-height: 1.3;
    text-align: center;
    transform: translate(-50%, calc(-100% - 12px));
  }
  .point-bubble.below {
    transform: translate(-50%, 12px);
  }
  .point-bubble.right {
    transform: translate(12px, -50%);
  }
  .point-bubble.left {
    transform: translate(calc(-100% - 12px), -50%);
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
`;function On(e,t=window){let n=t.customCards??=[];n.some(t=>t.type===e.type)||n.push(e)}async function kn(e,t,n=()=>customElements){let r=()=>{let r=n();r.get(e)||r.define(e,t)};r(),await n().whenDefined(`home-assistant`),r()}var An=new Map;function jn(e){let t=An.get(e);return t===void 0&&(t=new Intl.DateTimeFormat(`en-US`,{timeZone:e,hourCycle:`h23`,year:`numeric`,month:`2-digit`,day:`2-digit`,hour:`2-digit`,minute:`2-digit`,second:`2-digit`}),An.set(e,t)),t}function Mn(e,t){let n={};for(let r of jn(t).formatToParts(new Date(e)))r.type!==`literal`&&(n[r.type]=Number(r.value));return n}function Nn(e,t){let n=Mn(e,t);return Date.UTC(n.year??1970,(n.month??1)-1,n.day??1,n.hour??0,n.minute??0,n.second??0)-Math.floor(e/1e3)*1e3}function Pn(e,t){let n=Mn(e*1e3,t),r=(e,t=2)=>String(e??0).padStart(t,`0`);return`${r(n.year,4)}-${r(n.month)}-${r(n.day)}T${r(n.hour)}:${r(n.minute)}`}function Fn(e,t){let n=/^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2})(?::(\d{2}))?$/.exec(e);if(n===null)return null;let[,r,i,a,o,s,c]=n,l=Date.UTC(Number(r),Number(i)-1,Number(a),Number(o),Number(s),Number(c??0));if(!Number.isFinite(l))return null;let u=[Nn(l-864e5,t),Nn(l,t)];u.sort((e,t)=>t-e);for(let e of u){let n=l-e;if(Nn(n,t)===e)return n/1e3}return(l-(u[1]??0))/1e3}function In(e,t,n,r=!1,i=!1){let a=t.time_format===`12`||t.time_format!==`24`&&void 0;return new Intl.DateTimeFormat(t.language,{timeZone:n,weekday:`short`,...i?{}:{day:`numeric`,month:`short`,year:`numeric`},hour:`2-digit`,minute:`2-digit`,...r?{second:`2-digit`}:{},...a===void 0?{}:{hour12:a}}).format(new Date(e*1e3))}function q(e,t,n,r){var i=arguments.length,a=i<3?t:r===null?r=Object.getOwnPropertyDescriptor(t,n):r,o;if(typeof Reflect==`object`&&typeof Reflect.decorate==`function`)a=Reflect.decorate(e,t,n,r);else for(var s=e.length-1;s>=0;s--)(o=e[s])&&(a=(i<3?o(a):i>3?o(t,n,a):o(t,n))||a);return i>3&&a&&Object.defineProperty(t,n,a),a}var J=class e extends j{constructor(...e){super(...e),this.revision=0,this.unit=``,this.strings=new bn(this,()=>this.hass)}timeZone(){let e=Intl.DateTimeFormat().resolvedOptions().timeZone;return this.hass?.locale?.time_zone===`local`?e:this.hass?.config.time_zone??e}willUpdate(){let t=this.view;t!==void 0&&t!==this.styledView&&(this.styledView=t,s(this.renderRoot,[...e.elementStyles,t.historyBarStyles]))}render(){let e=this.controller;if(e===void 0)return D;let t=this.hass?.locale??{language:this.hass?.language??`en`},n=this.timeZone(),r=this.view,i=e.mode===`history`&&r!==void 0&&e instanceof r.TimeController?e:void 0,a=i!==void 0,o=In(e.shownTimeMs()/1e3,t,n,!1,!a),s=this.strings.t;return T`
      <div class="row">
        <div class="modes" role="group" aria-label=${s(`card.time.modes`)}>
          <button
            type="button"
            class="mode live"
            aria-pressed=${!a}
            @click=${()=>{e.setMode(`live`)}}
          >
            ${s(`card.time.live`)}
          </button>
          <button
            type="button"
            class="mode history"
            aria-pressed=${a}
            @click=${()=>{e.setMode(`history`)}}
          >
            ${s(`card.time.history`)}
          </button>
        </div>
        ${i!==void 0&&r!==void 0?r.renderHistoryChoices(i,s):T`<span class="time live-time">${o}</span>`}
      </div>
      ${i!==void 0&&r!==void 0?r.renderHistoryRows(this,i,o,n,s):D}
    `}static{this.styles=o`
    :host {
      display: block;
      padding: 4px 12px 8px;
      font-size: 0.8125rem;
      color: var(--primary-text-color, #212121);
    }
    /* History: a bar as wide as the card; its rows wrap and compact on a narrow card. */
    :host(:not([overlay])) {
      container-type: inline-size;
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
    .time {
      font-variant-numeric: tabular-nums;
      color: var(--secondary-text-color, #727272);
    }
    /* A phone: smaller gaps and mode buttons, so the range's row fits in one line. */
    @container (max-width: 420px) {
      .row {
        gap: 6px 4px;
      }
      .mode {
        padding: 4px 8px;
      }
    }
  `}};q([M({attribute:!1})],J.prototype,`controller`,void 0),q([M({attribute:!1})],J.prototype,`view`,void 0),q([M({attribute:!1})],J.prototype,`hass`,void 0),q([M({type:Number})],J.prototype,`revision`,void 0),q([M()],J.prototype,`unit`,void 0),customElements.get(`roomcanvas-time-bar`)===void 0&&customElements.define(`roomcanvas-time-bar`,J);var Ln;function Rn(){try{return document.createElement(`canvas`).getContext(`webgl2`)}catch{return null}}function zn(){if(Ln===void 0){let e=Rn();Ln=e!==null,e?.getExtension(`WEBGL_lose_context`)?.loseContext()}return Ln}var Bn=`M17,18V5H7V18L12,15.82L17,18M17,3A2,2 0 0,1 19,5V21L12,18L5,21V5C5,3.89 5.9,3 7,3H17M11,7H13V9H15V11H13V13H11V11H9V9H11V7Z`,Vn=`M19,21H8V7H19M19,5H8A2,2 0 0,0 6,7V21A2,2 0 0,0 8,23H19A2,2 0 0,0 21,21V7A2,2 0 0,0 19,5M16,1H4A2,2 0 0,0 2,3V17H4V3H16V1Z`,Hn=e=>T`<svg viewBox="0 0 24 24" aria-hidden="true"><path d=${e} fill="currentColor" /></svg>`;function Un(e,t,n,r,i){return T`${e.length+t.length===0?D:T`<div class="views" role="toolbar" aria-label=${i(`card.views.toolbar`)}>
          ${e.map(e=>T`<button
                type="button"
                class="view-chip"
                @click=${()=>{r.select(e)}}
              >
                ${e.name}
              </button>`)}
          ${t.map(e=>T`<span class="view-chip saved">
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
                  title=${i(`card.views.copy_title`)}
                  aria-label=${i(`card.views.copy`,{name:e.name})}
                  @click=${()=>{r.copy(e)}}
                >
                  ${Hn(Vn)}
                </button>
                <button
                  type="button"
                  class="view-delete"
                  title=${i(`card.views.delete_title`)}
                  aria-label=${i(`card.views.delete`,{name:e.name})}
                  @click=${()=>{r.remove(e)}}
                >
                  ×
                </button>
              </span>`)}
          ${n===void 0?D:T`<span class="view-notice">${n}</span>`}
        </div>`}
    <button
      class="save-view"
      type="button"
      title=${i(`card.views.save`)}
      aria-label=${i(`card.views.save`)}
      @click=${r.save}
    >
      ${Hn(Bn)}
    </button>`}function Wn(e,t,n){return T`<div class="view-yaml" role="dialog" aria-label=${n(`card.views.yaml`)}>
    <textarea readonly rows="3" .value=${e} @focus=${Gn}></textarea>
    <button type="button" @click=${t}>${n(`card.views.close`)}</button>
  </div>`}function Gn(e){e.target.select()}var Kn=o`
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
`,Y=[.949,.945,.933],qn=[.843,.188,.122],Jn=[.129,.4,.675];function Yn(e,t){let n=Math.min(1,Math.max(0,e)),r=t?Jn:qn,i=(e,t)=>e+(t-e)*n;return[i(Y[0],r[0]),i(Y[1],r[1]),i(Y[2],r[2])]}function Xn(e,t,n,r=`en`){return e==null?`–`:`${new Intl.NumberFormat(r,{maximumFractionDigits:0}).format(e*100)} % ${n?`below`:`above`} ${t}`}var Zn=`outside`,X;function Qn(e,t,n,r,i){if(X?.series===e&&X.steps===r&&X.quantity===n&&X.end===i)return X.out;let a=[];for(let[e,r]of Object.entries(t.sensors)){let t=r?.[n];t!==void 0&&a.push([e,t])}let o=t.outdoor[n];o!==void 0&&a.push([Zn,o]);let s=[],c=[];for(let[e,r]of Object.entries(t.rooms)){let t=r?.[n];t!==void 0&&s.push([e,t]),r?.window!==void 0&&c.push([e,r.window])}let l=(t,n)=>{let r=e[t],i=r===void 0?-1:qt(r,n);return i<0?null:r?.value[i]??null},u=r.map((e,t)=>{let n={};for(let[t,r]of a)n[t]=l(r,e);let o={};for(let[t,n]of s)o[t]=l(n,e);let u={};for(let[t,n]of c)u[t]=l(n,e);let d=r[t+1]??Math.max(i,e);return{length:Math.max(0,d-e),sources:n,rooms:o,windows:u}});return X={series:e,steps:r,quantity:n,end:i,out:u},u}function $n(e){return+!e.every(e=>Math.abs(e-Math.round(e))<1e-6)}function er(e,t){return T`<div class="legend-scale">
    <div class="legend-bar" style="background: linear-gradient(${e})"></div>
    <div class="legend-ticks">
      ${t.map(e=>T`<span style="left: ${(e.position*100).toFixed(2)}%">${e.label}</span>`)}
    </div>
  </div>`}function tr(e,t,n,r,i){let{spec:a,unit:o,kind:s}=t,c=Ke(a,n),l=$n(c.ticks.map(e=>e.value)),u=$n([a.min,a.max]),d=i(`choice.quantity.${e}`),f=i(`card.legend.range.${s}`,{min:V(a.min,r,u,u),max:V(a.max,r,u,u),unit:o});return T`<div class="legend" aria-label=${i(`card.legend.scale`,{quantity:d})}>
    <span class="legend-title"
      >${d} (${o})<span
        class="legend-range ${s}"
        title=${i(s===`auto`?`card.legend.range_auto_title`:`card.legend.range_set_title`)}
        >${f}</span
      ></span
    >
    ${c.below===null?D:T`<span class="out below" title=${i(`card.legend.below`)}
            >◀ ${H(c.below,o,r)}</span
          >`}
    ${er(c.gradient,c.ticks.map(e=>({label:V(e.value,r,l,l),position:e.position})))}
    ${c.above===null?D:T`<span class="out above" title=${i(`card.legend.above`)}
            >${H(c.above,o,r)} ▶</span
          >`}
  </div>`}var nr=[0,25,50,75,100];function rr(e,t,n,r){let i=e.below?Jn:qn,a=r(e.below?`card.legend.share_below`:`card.legend.share_above`,{value:H(e.value,t,n)});return T`<div class="legend share" aria-label=${a}>
    <span class="legend-title"
      >${a}<span class="legend-range">${r(`card.legend.share_range`)}</span></span
    >
    ${er(`to right, ${I(Y)} 0%, ${I(i)} 100%`,nr.map(e=>({label:V(e,n,0,0),position:e/100})))}
  </div>`}var ir=o`
  .legend {
    display: flex;
    align-items: center;
    gap: 8px;
    padding: 8px 16px 4px;
    font-size: 0.75rem;
    color: var(--secondary-text-color, #727272);
  }
  /* Two lines (the quantity, the range) no taller than the bar with its ticks. */
  .legend-title {
    display: flex;
    flex-direction: column;
    line-height: 13px;
    white-space: nowrap;
    color: var(--primary-text-color, #212121);
  }
  .legend-range {
    color: var(--secondary-text-color, #727272);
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
  /* One line as tall as the room under the bar: an inherited taller line (Home Assistant's
     20px) would reach past the card's bottom edge. */
  .legend-ticks span {
    position: absolute;
    top: 12px;
    line-height: 14px;
    transform: translateX(-50%);
    white-space: nowrap;
  }
  .out {
    white-space: nowrap;
    font-weight: 600;
    color: var(--primary-text-color, #212121);
  }
`,ar=`M12 5V1L7 6l5 5V7a6 6 0 1 1-6 6H4a8 8 0 1 0 8-8z`;function or(e,t){return T`<button
    class="reset"
    type="button"
    title=${t(`card.stage.reset`)}
    aria-label=${t(`card.stage.reset`)}
    @click=${e}
  >
    <svg viewBox="0 0 24 24" aria-hidden="true">
      <path d=${ar} fill="currentColor" />
    </svg>
  </button>`}function sr(e,t,n){return T`<label class="slice" title=${n(`card.stage.slice_title`)}>
    <input
      type="range"
      min=${At[0]}
      max=${At[1]}
      step="0.05"
      .value=${String(e)}
      aria-label=${n(`card.stage.slice`)}
      @input=${e=>{let n=Number(e.target.value);Number.isFinite(n)&&t(n)}}
    />
    <span>${e.toFixed(2)} m</span>
  </label>`}function cr(e){let t=e.getBoundingClientRect();return[...e.children].flatMap(e=>e instanceof HTMLCanvasElement||e.matches(`.point-bubble, .point-marker`)?[]:e.matches(`.views`)?[...e.children]:[e]).flatMap(e=>{let n=e.getBoundingClientRect();return n.width===0||n.height===0?[]:[{left:n.left-t.left,top:n.top-t.top,right:n.right-t.left,bottom:n.bottom-t.top}]})}var lr=o`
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
`;function ur(e){return e instanceof _t?{kind:`choose-home`,homes:e.homes}:{kind:`failed`,message:e instanceof Error?e.message:String(e)}}var dr=new Set([`surfaces`,`volume`,`slice`]);function fr(e){return dr.has(e)}function pr(e,t,n){switch(e.kind){case`no-webgl2`:return T`<p class="message" role="alert">${n(`card.status.no_webgl2`)}</p>`;case`failed`:return T`<p class="message" role="alert">
        ${n(`card.status.failed`,{message:e.message})}
      </p>`;case`context-lost`:return T`<p class="status">${n(`card.status.context_lost`)}</p>`;case`choose-home`:return D;case`idle`:return T`<p class="status">${n(`card.status.starting`)}</p>`;case`loading`:{let t=e.total>0?e.loaded/e.total:0;return T`<div
          class="progress"
          role="progressbar"
          aria-valuemin="0"
          aria-valuemax="100"
          aria-valuenow=${Math.round(t*100)}
        >
          <div class="progress-bar" style="width: ${(t*100).toFixed(1)}%"></div>
        </div>
        <p class="status">${n(`card.status.loading`,{percent:Math.round(t*100)})}</p>`}case`ready`:return t===void 0?D:T`<p class="status">${n(`card.status.fallback.${t}`)}</p>`}}function mr(e,t){return e.kind===`choose-home`?T`<div class="choose-home" role="alert">
    <p>${t(`card.status.choose_home.title`,{count:e.homes.length})}</p>
    <ul>
      ${e.homes.map(e=>T`<li>${e.title} <code>entry: ${e.entry_id}</code></li>`)}
    </ul>
    <p>${t(`card.status.choose_home.how`)}</p>
  </div>`:D}var hr=o`
  .choose-home {
    position: absolute;
    inset: 0;
    overflow: auto;
    padding: 16px 20px;
    font-size: 1rem;
    line-height: 1.5;
  }
  .choose-home p,
  .choose-home ul {
    margin: 0 0 8px;
  }
  .choose-home code {
    font-size: 0.8125rem;
    color: var(--secondary-text-color, #727272);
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
`,gr=[Dn,Kn,o`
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
  /* History: the view keeps its live height (set on it); the card grows by the bar's. Only a
     container that cannot grow (its height fixed from outside) takes room from the view. */
  .stage.kept {
    flex: 0 1 auto;
  }
  roomcanvas-time-bar:not([overlay]) {
    flex: none;
  }
  .stage canvas {
    position: absolute;
    inset: 0;
    width: 100%;
    height: 100%;
    display: block;
    touch-action: none;
  }
`,lr,ir,hr];function _r(e,t){return e===t?!1:e===void 0||t===void 0||e.connection!==t.connection||e.themes!==t.themes||e.language!==t.language||e.config.time_zone!==t.config.time_zone||e.user?.id!==t.user?.id||JSON.stringify(e.config.unit_system)!==JSON.stringify(t.config.unit_system)||JSON.stringify(e.locale)!==JSON.stringify(t.locale)}function vr(e){return e===void 0?``:`${e.language} ${e.config.unit_system.temperature}`}var yr=class{constructor(e,t=Date.now){this.openHistory=e,this.now=t,this.mode=`live`,this.threshold={enabled:!1,value:0,below:!1},this.shares=void 0,this.roles=void 0,this.series={},this.steps=[],this.range={start:0,end:1}}values(){}shownTimeMs(){return this.now()}setMode(e){e===`history`&&this.openHistory()}},br=class{constructor(e,t,n){this.host=e,this.timeHost=t,this.context=n,this.liveTime=new yr(()=>{this.openHistory()})}get time(){return this.history??this.liveTime}async openHistory(){let e=this.history??await this.loadHistory();e!==void 0&&this.context().config?.time_bar===!0&&e.setMode(`history`)}async loadHistory(){this.load??=import(`./history-bar-DOVryygk.js`);let e;try{e=await this.load}catch{this.load=void 0;return}if(this.history!==void 0)return this.history;let t=new e.TimeController(this.timeHost);this.host.addController(t);let{config:n,hass:r,home:i,unit:a}=this.context();return n!==void 0&&t.configure(n),r!==void 0&&i!==void 0&&n!==void 0&&t.setContext(r,i.entry_id,n.quantity,a),this.history=t,this.view=e,this.host.requestUpdate(),t}},Z={columns:12,rows:6,min_columns:6,min_rows:4},Q={rowHeight:56,rowGap:8};function xr(e,t=Q){return e>0?Math.ceil(e/(t.rowHeight+t.rowGap)):0}function Sr(e){return 6+(e>0?Math.ceil(e/50):0)}function Cr(e,t,n=Q){let r=xr(e,n);if(r===0)return{...Z};let i=Math.max(Z.min_rows,t??Z.rows);return{...Z,rows:i+r,min_rows:i+r}}function wr(e){let{grid_options:t,layout_options:n}=e,r=t?.rows??n?.grid_rows;return typeof r==`number`&&r>0?r:void 0}function Tr(e){let t=(t,n)=>{let r=e.getPropertyValue(t).trim();return r.endsWith(`px`)&&parseFloat(r)||n};return{rowHeight:t(`--row-height`,Q.rowHeight),rowGap:t(`--row-gap`,Q.rowGap)}}var Er=class{constructor(e,t){this.host=e,this.parts=t,this.extraHeight=0,this.askedRows=Cr(0,void 0).rows,this.watchedBar=null,this.barObserver=new ResizeObserver(()=>{this.fit()}),e.addController(this)}hostDisconnected(){this.barObserver.disconnect(),this.watchedBar=null}configure(e){this.configuredRows=wr(e)}cardSize(){return Sr(this.extraHeight)}gridOptions(){return Cr(this.extraHeight,this.configuredRows,Tr(getComputedStyle(this.host)))}keepLiveHeights(e){if(!e)this.liveHeights=void 0;else if(this.liveHeights===void 0){let{frame:e,stage:t}=this.parts(),n=t?.clientHeight??0,r=e?.clientHeight??0;n>0&&r>0&&(this.liveHeights={card:r,stage:n})}}fit(){let{frame:e,stage:t}=this.parts(),n=this.liveHeights;if(e===null||t===null)return;t.classList.toggle(`kept`,n!==void 0),t.style.height=n===void 0?``:`${String(n.stage)}px`;let r=e.querySelector(`:scope > roomcanvas-time-bar`);r!==this.watchedBar&&(this.watchedBar!==null&&this.barObserver.unobserve(this.watchedBar),r!==null&&this.barObserver.observe(r),this.watchedBar=r);let i=0;if(n!==void 0){i=n.stage-n.card;for(let n of e.children){if(n===t||!(n instanceof HTMLElement))continue;let e=getComputedStyle(n);i+=n.offsetHeight+parseFloat(e.marginTop)+parseFloat(e.marginBottom)}i=Math.max(0,Math.ceil(i))}if(i===this.extraHeight)return;this.extraHeight=i;let{rows:a}=this.gridOptions();a!==this.askedRows&&(this.askedRows=a,this.host.layout===`grid`&&this.host.dispatchEvent(new Event(`card-updated`,{bubbles:!0,composed:!0})))}},Dr=[500,1e3,2e3,5e3,1e4],Or=class{constructor(e,t){this.onValues=e,this.onError=t,this.generation=0,this.attempts=0,this.reloaded=!1}start(e,t){this.stop();let n=++this.generation,r=()=>{this.retryTimer=void 0,e.subscribeMessage(e=>{if(n===this.generation){if(`values`in e){this.attempts=0;let t=this.reloaded;this.reloaded=!1,this.onValues(e.values,t)}else this.unsubscribe=void 0,this.reloaded=!0,this.retry(r)}},{type:`roomcanvas/subscribe`,entry_id:t},{resubscribe:!0}).then(e=>{n===this.generation?this.unsubscribe=e:e().catch(()=>void 0)}).catch(e=>{n===this.generation&&(this.onError(e),this.retry(r))})};r()}retry(e){let t=Dr[Math.min(this.attempts,Dr.length-1)]??1e4;this.attempts+=1,this.retryTimer=setTimeout(e,t)}stop(){this.generation+=1,this.retryTimer!==void 0&&clearTimeout(this.retryTimer),this.retryTimer=void 0,this.attempts=0,this.reloaded=!1;let e=this.unsubscribe;this.unsubscribe=void 0,e!==void 0&&e().catch(()=>void 0)}};function kr(e,t,n){let r={};for(let i of t){let t=e?.rooms[i.id]?.[n];r[i.id]=t?.value??null}return r}function Ar(e,t,n){let r={};for(let i of t){let t=e?.sensors[i.sensor]?.[n]?.value;r[i.sensor]=typeof t==`number`?t:null}return r}function jr(e,t,n){let r={};for(let i of t){let t=e?.rooms[i.id]?.[n];r[i.id]=t===void 0||t.boundary===null?null:{value:t.boundary,gain:t.boundary_gain}}return r}var Mr=.5;function Nr(e,t,n,r,i,a=!1){if(i===null||!Number.isFinite(i))return null;if(t.outdoor||e.rule===`outdoor`)return{value:i,gain:1};let o=e.rooms[t.id];return o===void 0?null:o.always_open||a?{value:i,gain:1}:n!==`temperature`||r===null||!Number.isFinite(r)?null:{value:r-o.k*(r-i),gain:e.closed_gain}}var Pr=class{constructor(e,t){this.host=e,this.reloaded=t,this.client=new Or((e,t)=>{let n=this.values;this.values=e,this.host.requestUpdate(`live`,n),t&&this.reloaded()},e=>{console.warn(`RoomCanvas: the live values could not be subscribed to`,e)}),e.addController(this)}hostDisconnected(){this.stop()}start(e,t){this.entry=t,this.follow(e)}follow(e){this.entry!==void 0&&e!==this.connection&&(this.connection=e,e!==void 0&&this.client.start(e,this.entry))}stop(){this.client.stop(),this.entry=void 0,this.connection=void 0,this.values=void 0}};function Fr(){let e={type:$e,name:et,description:z(void 0,`card.picker.description`),preview:!0,documentationURL:tt};On(e),B(void 0).then(()=>{e.description=z(void 0,`card.picker.description`)})}var Ir=6,Lr=class{constructor(e,t){this.host=e,this.target=t,this.hoverPoint=null,this.closeBubble=()=>{this.setBubble(void 0)},this.showDetails=()=>{let e=this.bubble?.entityId;e!==void 0&&this.moreInfo(e)},this.onPointerDown=e=>{this.pointerDown={x:e.clientX,y:e.clientY,id:e.pointerId}},this.onPointerUp=e=>{let t=this.pointerDown;if(this.pointerDown=void 0,t?.id!==e.pointerId||Math.hypot(e.clientX-t.x,e.clientY-t.y)>Ir)return;let n=this.target.scene();if(n===void 0)return;let r=n.canvas.getBoundingClientRect(),i=e.clientX-r.left,a=e.clientY-r.top;if(this.target.readsPoints()){this.openBubble(n,i,a);return}let o=n.roomAt(i,a),s=o===null?void 0:this.target.entityOf(o);s!==void 0&&this.moreInfo(s)},this.onPointerMove=e=>{if(e.pointerType!==`mouse`||e.buttons!==0)return;let t=e.currentTarget.getBoundingClientRect();this.hoverPoint={x:e.clientX-t.left,y:e.clientY-t.top},this.hoverRequest??=requestAnimationFrame(()=>{this.hoverRequest=void 0,this.updateHover()})},this.onPointerLeave=()=>{this.hoverPoint=null,this.updateHover()},this.onKeyDown=e=>{e.key===`Escape`&&this.closeBubble()},this.onDocumentPointerDown=e=>{this.bubble!==void 0&&!e.composedPath().includes(this.host)&&this.closeBubble()},e.addController(this)}hostConnected(){document.addEventListener(`keydown`,this.onKeyDown),document.addEventListener(`pointerdown`,this.onDocumentPointerDown)}hostDisconnected(){document.removeEventListener(`keydown`,this.onKeyDown),document.removeEventListener(`pointerdown`,this.onDocumentPointerDown)}attach(e){this.detach(),this.canvas=e,e.addEventListener(`pointerdown`,this.onPointerDown),e.addEventListener(`pointerup`,this.onPointerUp),e.addEventListener(`pointermove`,this.onPointerMove),e.addEventListener(`pointerleave`,this.onPointerLeave)}detach(){let e=this.canvas;e!==void 0&&(e.removeEventListener(`pointerdown`,this.onPointerDown),e.removeEventListener(`pointerup`,this.onPointerUp),e.removeEventListener(`pointermove`,this.onPointerMove),e.removeEventListener(`pointerleave`,this.onPointerLeave)),this.canvas=void 0,this.hoverRequest!==void 0&&cancelAnimationFrame(this.hoverRequest),this.hoverRequest=void 0,this.pointerDown=void 0,this.setBubble(void 0)}refreshBubble(){let e=this.bubble,t=this.target.scene();if(e===void 0||t===void 0)return;let n=this.target.format(t.surfaceValue(e.samplePoint));n!==void 0&&n!==e.value&&this.setBubble({...e,value:n})}placeBubble(){let e=this.bubble;e!==void 0&&this.setBubble({...e})}setBubble(e){if(e===this.bubble)return;let t=this.target.scene();this.bubble=e===void 0||t===void 0?e:Rr(e,t);let n=this.bubble?.placement?.hidesChip===!0?this.bubble.room:null;t?.hideLabel(n)===!0&&this.target.requestRender(),this.host.requestUpdate()}moreInfo(e){this.host.dispatchEvent(new CustomEvent(`hass-more-info`,{detail:{entityId:e},bubbles:!0,composed:!0}))}openBubble(e,t,n){let r=e.surfacePointAt(t,n);r===null?this.closeBubble():(this.setBubble({x:t,y:n,point:r.point,samplePoint:r.samplePoint,room:r.room,roomName:this.target.roomName(r.room),value:``,entityId:this.target.entityOf(r.room)}),this.refreshBubble())}updateHover(){let e=this.target.scene();if(e===void 0)return;let t=this.hoverPoint,n=t===null?null:e.roomAt(t.x,t.y);e.setHighlight(n)&&this.target.requestRender(),e.canvas.style.cursor=n===null?``:`pointer`}};function Rr(e,t){let n=t.labelLayout(),r=n.find(t=>t.room===e.room)?.box,i=n.filter(t=>t.room!==e.room).map(e=>e.box),a={width:t.canvas.clientWidth,height:t.canvas.clientHeight};return{...e,placement:Tn(e,a,r,i)}}var zr=class{constructor(e,t){this.host=e,this.target=t,this.onScreen=!1,this.pending=!1,this.onContextLost=e=>{e.preventDefault(),this.target.lost()},this.onContextRestored=()=>{this.target.restored()&&this.request()},this.onVisibilityChange=()=>{document.visibilityState===`visible`&&(this.target.shown(),this.pending&&this.request())},e.addController(this)}hostConnected(){document.addEventListener(`visibilitychange`,this.onVisibilityChange)}hostDisconnected(){document.removeEventListener(`visibilitychange`,this.onVisibilityChange)}canDraw(){return this.onScreen&&document.visibilityState===`visible`}observe(e,t){this.reset(),this.canvas=t,t.addEventListener(`webglcontextlost`,this.onContextLost),t.addEventListener(`webglcontextrestored`,this.onContextRestored),this.resizeObserver=new ResizeObserver(()=>{this.target.resized(e.clientWidth,e.clientHeight)&&this.request(!0)}),this.resizeObserver.observe(e),this.intersectionObserver=new IntersectionObserver(e=>{this.onScreen=e.some(e=>e.isIntersecting),this.onScreen&&(this.target.shown(),this.pending&&this.request())}),this.intersectionObserver.observe(e)}request(e=!1){this.pending=!0,this.canDraw()&&this.target.ready()&&(e?this.drawFrame():this.frameRequest??=requestAnimationFrame(()=>{this.frameRequest=void 0,this.drawFrame()}))}reset(){this.canvas?.removeEventListener(`webglcontextlost`,this.onContextLost),this.canvas?.removeEventListener(`webglcontextrestored`,this.onContextRestored),this.canvas=void 0,this.resizeObserver?.disconnect(),this.resizeObserver=void 0,this.intersectionObserver?.disconnect(),this.intersectionObserver=void 0,this.frameRequest!==void 0&&cancelAnimationFrame(this.frameRequest),this.frameRequest=void 0,this.pending=!1,this.onScreen=!1}drawFrame(){if(!this.pending||!this.target.ready())return;this.pending=!1;let e=this.target.draw();this.host.dispatchEvent(new Event(`roomcanvas-rendered`)),e&&this.request()}};async function Br(e,t,n,r){let i;try{let a=import(`./scene-chunk-DY2HXZhx.js`),o=await gn(e,t.entry);if(performance.mark(`roomcanvas-home-answered`),!r.current())return;r.home(o);let s=o.bundle.distance_volumes,c=dr.has(t.mode)&&St(s)?s:void 0,l=await vn(e,o,(e,t)=>{r.progress(e,t)},c?.images.map(e=>e.file)??[]);performance.mark(`roomcanvas-files-fetched`);let u=await a;if(!r.current())return;let{sliceHeight:d,volume:f}=n(u);if(i=new u.HomeScene,await i.load({bundle:o.bundle,model:l.model,structure:l.structure,...c===void 0?{}:{distances:{spec:c,images:l.distanceImages,power:o.idw_power,rule:o.boundaries.rule,otherRoomGain:o.boundaries.other_room_gain}}},{wallHeight:t.wall_height,ceiling:t.ceiling,labels:t.labels,sensors:t.sensors,field:Ur(t),sliceHeight:d,...f===void 0?{}:{volume:f}}),performance.mark(`roomcanvas-scene-built`),!r.current()){i.dispose();return}return{home:o,scene:i,surfaces:c!==void 0}}catch(e){throw i?.dispose(),e}}function Vr(e,t){if(e.mode!==`volume`||t===void 0)return;let{min:n,comfort:r,max:i}=t;return{transfer:It({transfer:e.transfer,min:n,comfort:r,max:i,threshold:e.threshold??Ft(r,i),opacity:e.opacity})}}function Hr(e){return JSON.stringify([Ur(e),e.entry,e.wall_height,e.ceiling,e.labels,e.sensors])}function Ur(e){return e.mode===`volume`||e.mode===`slice`?e.mode:`surfaces`}function Wr(e){return JSON.stringify([e.files,e.boundaries,e.idw_power])}async function Gr(e,t,n){try{return Wr(await gn(e,t))!==Wr(n)}catch{return!1}}function Kr(e){return[qr(e[0]),qr(e[1]),qr(e[2])]}function qr(e){let t=Math.round(e*1e3)/1e3;return Object.is(t,-0)?0:t}function Jr(e){return/^[A-Za-z0-9][A-Za-z0-9 _.()/-]*$/.test(e)&&!/^(true|false|null|yes|no|on|off|~)$/i.test(e)&&!/^[-+.\d]/.test(e)&&!e.endsWith(` `)?e:JSON.stringify(e)}function Yr(e){let t=e=>`[${Kr(e).join(`, `)}]`;return`- name: ${Jr(e.name)}\n  position: ${t(e.position)}\n  target: ${t(e.target)}\n`}function Xr(e){for(let t=1;;t+=1){let n=`View ${t}`;if(!e.includes(n))return n}}function Zr(e){return`roomcanvas-card.views.${e}`}var Qr=class{constructor(e,t){this.storage=e,this.entryId=t}list(){let e;try{e=this.storage?.getItem(Zr(this.entryId))??null}catch{return[]}if(e===null)return[];try{return nn(JSON.parse(e))}catch{return[]}}save(e,t,n=[]){let r=this.list();if(r.length>=20)return;let i={name:Xr([...n,...r.map(e=>e.name)]),position:Kr(e),target:Kr(t)};return this.write([...r,i])?i:void 0}remove(e){let t=this.list(),n=t.filter(t=>t.name!==e);n.length!==t.length&&this.write(n)}write(e){try{return e.length===0?this.storage?.removeItem(Zr(this.entryId)):this.storage?.setItem(Zr(this.entryId),JSON.stringify(e)),this.storage!==void 0}catch{return!1}}},$r=2500,ei=class{constructor(e,t){this.host=e,this.target=t,this.saved=[],this.handlers={select:e=>{this.target.moving(),this.target.scene()?.setView(e,!0)&&this.target.requestRender()},save:()=>{let e=this.target.scene()?.cameraPose;if(e===void 0||this.store===void 0)return;let t=this.target.configured().map(e=>e.name),n=this.store.save(e.position,e.target,t);this.saved=this.store.list();let r=this.target.t;this.showNotice(n===void 0?r(`card.views.not_kept`):r(`card.views.saved`,{name:n.name}))},copy:e=>{let t=Yr(e),n=navigator.clipboard;n===void 0?this.setYaml(t):n.writeText(t).then(()=>{this.showNotice(this.target.t(`card.views.copied`,{name:e.name}))},()=>{this.setYaml(t)})},remove:e=>{this.store?.remove(e.name),this.saved=this.store?.list()??[],this.host.requestUpdate()}},e.addController(this)}hostDisconnected(){clearTimeout(this.noticeTimer),this.notice=void 0}open(e){this.store=new Qr(ti(),e),this.saved=this.store.list(),this.host.requestUpdate()}close(){this.store=void 0,this.yamlText=void 0}render(){let e=this.target.t,t=Un(this.target.configured(),this.saved,this.notice,this.handlers,e);return this.yamlText===void 0?[t]:[t,Wn(this.yamlText,()=>{this.setYaml(void 0)},e)]}setYaml(e){this.yamlText=e,this.host.requestUpdate()}showNotice(e){this.notice=e,this.host.requestUpdate(),clearTimeout(this.noticeTimer),this.noticeTimer=window.setTimeout(()=>{this.notice=void 0,this.host.requestUpdate()},$r)}};function ti(){try{return window.localStorage}catch{return}}var $=class extends j{constructor(...e){super(...e),this.strings=new bn(this,()=>this.hass),this.sceneStatus={kind:`idle`},this.live=new Pr(this,()=>{this.reloadIfHomeChanged()}),this.timeRevision=0,this.historyFit=new Er(this,()=>({frame:this.frame,stage:this.stage})),this.sceneGeneration=0,this.sceneKey=``,this.surfacesShown=!1,this.feedSource={scene:()=>this.scene,home:()=>this.home,config:()=>this.config,hass:()=>this.hass,live:()=>this.live.values,time:()=>this.time,surfaces:()=>this.surfacesShown,sliceHeight:()=>this.sliceHeight,stage:()=>this.stage,requestRender:()=>{this.requestRender()},changed:()=>{this.pointer.refreshBubble()}},this.labelRevision=0,this.requestRender=()=>{this.renderScheduler.request()},this.renderScheduler=new zr(this,{ready:()=>this.scene!==void 0&&this.sceneStatus.kind!==`context-lost`,draw:()=>{let e=this.scene;if(e===void 0)return!1;let t=e.render(this.history?.playing!==!0);return e.labelRevision!==this.labelRevision&&(this.labelRevision=e.labelRevision,this.pointer.placeBubble()),t},shown:()=>{this.history?.wake()},resized:(e,t)=>this.scene?.resize(e,t)===!0&&(this.pointer.closeBubble(),!0),lost:()=>{this.sceneStatus.kind===`ready`&&(this.sceneStatus={kind:`context-lost`})},restored:()=>this.sceneStatus.kind===`context-lost`&&(this.sceneStatus={kind:`ready`},this.scene?.contextRestored(),!0)}),this.pointer=new Lr(this,{scene:()=>this.scene,readsPoints:()=>this.surfacesShown,entityOf:e=>{let t=this.config?.quantity;return t===void 0?void 0:this.home?.rooms[e]?.[t]},roomName:e=>this.home?.bundle.rooms.find(t=>t.id===e)?.name??e,format:e=>{let t=this.unit();return t===void 0?void 0:H(e,t,this.hass?.language??`en`)},requestRender:this.requestRender}),this.views=new ei(this,{scene:()=>this.scene,configured:()=>this.config?.views??[],moving:this.pointer.closeBubble,requestRender:this.requestRender,t:this.strings.t}),this.timeHost={timeChanged:()=>{this.feed?.push(),this.feed?.updateSun()},stateChanged:()=>{this.timeRevision+=1,this.history?.playing!==!0&&this.scene?.antialiased===!1&&this.requestRender()},canAnimate:()=>this.renderScheduler.canDraw()},this.times=new br(this,this.timeHost,()=>({config:this.config,hass:this.hass,home:this.home,unit:this.unit()})),this.onSliceHeight=e=>{this.sliceHeight=e,this.scene?.setSliceHeight(e)&&this.requestRender()},this.onResetView=()=>{this.pointer.closeBubble();let e=this.config?.views.find(e=>e.name===this.config?.view);(e===void 0?this.scene?.resetView():this.scene?.setView(e,!0))===!0&&this.requestRender()}}get time(){return this.times.time}get history(){return this.times.history}setConfig(e){this.config=dn(e),this.historyFit.configure(e),this.history?.configure(this.config)}getCardSize(){return this.historyFit.cardSize()}getGridOptions(){return this.historyFit.gridOptions()}static getStubConfig(){return fn()}static async getConfigElement(){return yn()}connectedCallback(){super.connectedCallback(),this.sceneStatus.kind===`idle`&&this.requestUpdate()}disconnectedCallback(){super.disconnectedCallback(),this.teardownScene()}shouldUpdate(e){return e.size!==1||!e.has(`hass`)||_r(e.get(`hass`),this.hass)}willUpdate(){this.historyFit.keepLiveHeights(this.barBelow())}updated(e){if(this.historyFit.fit(),this.config===void 0||this.hass===void 0||!this.isConnected)return;let t=Hr(this.config);if(this.sceneStatus.kind!==`idle`&&t!==this.sceneKey&&this.teardownScene(),this.sceneStatus.kind===`idle`){this.sceneKey=t,this.startScene();return}this.home!==void 0&&this.history?.setContext(this.hass,this.home.entry_id,this.config.quantity,this.unit()),this.live.follow(this.hass.connection);let n=e.get(`hass`);e.has(`hass`)&&n?.themes!==this.hass.themes&&this.feed?.applyTheme();let r=e,i=e.has(`hass`)&&vr(this.hass)!==vr(n);(r.has(`live`)||r.has(`config`)||i)&&this.feed?.push()}render(){let e=this.config,t=this.sceneStatus.kind===`ready`,n=this.pointer.bubble,r=this.strings.t;return T`
      <ha-card>
        ${e?.title?T`<h1 class="title">${e.title}</h1>`:D}
        <div class="stage">
          ${mr(this.sceneStatus,r)}
          ${t?or(this.onResetView,r):D}
          ${t&&e?.mode===`slice`&&this.surfacesShown?sr(this.sliceHeight??e.slice_height,this.onSliceHeight,r):D}
          ${this.time.mode===`live`?this.renderTimeBar(!0):D}
          ${t?this.views.render():D}
          ${t&&n!==void 0?En(n,this.stage?.clientWidth??0,this.pointer.showDetails,this.pointer.closeBubble,r):D}
        </div>
        ${t?this.feed?.legend(r)??D:D}
        ${this.time.mode===`live`?D:this.renderTimeBar(!1)}
        ${pr(this.sceneStatus,this.fieldFallback(),r)}
      </ha-card>
    `}barBelow(){return this.config?.time_bar===!0&&this.sceneStatus.kind===`ready`&&this.time.mode===`history`}fieldFallback(){let e=this.config?.mode;return e!==void 0&&fr(e)&&!this.surfacesShown?e:void 0}unit(){let{config:e,hass:t}=this;return e===void 0||t===void 0?void 0:xt(e.quantity,t)}renderTimeBar(e){return this.config?.time_bar!==!0||this.sceneStatus.kind!==`ready`?D:T`<roomcanvas-time-bar
      ?overlay=${e}
      .controller=${this.time}
      .view=${this.times.view}
      .hass=${this.hass}
      .revision=${this.timeRevision}
      .unit=${this.unit()??``}
    ></roomcanvas-time-bar>`}async startScene(){let e=this.hass,t=this.config;if(e===void 0||t===void 0)return;if(!zn()){this.sceneStatus={kind:`no-webgl2`};return}this.sceneStatus={kind:`loading`,loaded:0,total:0};let n=this.sceneGeneration,r=()=>n===this.sceneGeneration,i;try{i=await Br(e,t,e=>{this.feed??=new e.SceneFeed(this.feedSource);let n=Vr(t,this.feed.scaleSpec()?.spec);return{sliceHeight:this.sliceHeight??t.slice_height,volume:n}},{current:r,home:t=>{this.live.start(e.connection,t.entry_id)},progress:(e,t)=>{r()&&this.sceneStatus.kind===`loading`&&(this.sceneStatus={kind:`loading`,loaded:e,total:t})}})}catch(e){if(!r())return;this.sceneStatus=ur(e);return}if(i===void 0)return;let{scene:a,home:o}=i;this.home=o,this.surfacesShown=i.surfaces,this.scene=a,this.stage?.prepend(a.canvas),this.pointer.attach(a.canvas),a.labelObstacles=()=>this.stage===null?[]:cr(this.stage),a.onAsyncChange=()=>{this.requestRender()},a.enableControls(()=>{this.pointer.closeBubble(),this.requestRender()}),this.views.open(o.entry_id);let s=t.views.find(e=>e.name===t.view);s!==void 0&&a.setView(s,!1),this.stage!==null&&this.renderScheduler.observe(this.stage,a.canvas),this.feed?.reset(),this.feed?.applyTheme(),this.feed?.push(),this.feed?.startSun(()=>{this.timeRevision+=1}),this.sceneStatus={kind:`ready`}}async reloadIfHomeChanged(){let e=this.hass,t=this.home;e!==void 0&&t!==void 0&&await Gr(e,this.config?.entry,t)&&this.home===t&&(this.teardownScene(),this.requestUpdate())}teardownScene(){this.sceneGeneration+=1,this.renderScheduler.reset(),this.pointer.detach(),this.views.close();let e=this.scene;e!==void 0&&(e.canvas.remove(),e.dispose(),this.scene=void 0),this.feed?.reset(),this.surfacesShown=!1,this.home=void 0,this.live.stop(),this.sceneStatus={kind:`idle`}}static{this.styles=gr}};q([M({attribute:!1})],$.prototype,`hass`,void 0),q([N()],$.prototype,`config`,void 0),q([N()],$.prototype,`sceneStatus`,void 0),q([N()],$.prototype,`home`,void 0),q([N()],$.prototype,`sliceHeight`,void 0),q([N()],$.prototype,`timeRevision`,void 0),q([Fe(`.stage`)],$.prototype,`stage`,void 0),q([Fe(`ha-card`)],$.prototype,`frame`,void 0),kn($e,$),Fr();export{H as A,F as B,Zt as C,Kt as D,Yt as E,Qe as F,T as H,Le as I,ze as L,z as M,mt as N,Jt as O,Ze as P,He as R,Qt as S,Xt as T,o as U,D as V,Pn as _,kr as a,Ht as b,tr as c,Jn as d,Y as f,Fn as g,Qn as h,jr as i,xt as j,Lt as k,rr as l,Yn as m,Vr as n,Ar as o,Xn as p,Mr as r,Nr as s,$ as t,qn as u,Ut as v,Gt as w,Wt as x,Bt as y,P as z};