/*! Includes Lit, Copyright 2017 Google LLC, BSD-3-Clause */
var e=globalThis,t=e.ShadowRoot&&(e.ShadyCSS===void 0||e.ShadyCSS.nativeShadow)&&`adoptedStyleSheets`in Document.prototype&&`replace`in CSSStyleSheet.prototype,n=Symbol(),r=new WeakMap,i=class{constructor(e,t,r){if(this._$cssResult$=!0,r!==n)throw Error("CSSResult is not constructable. Use `unsafeCSS` or `css` instead.");this.cssText=e,this.t=t}get styleSheet(){let e=this.o,n=this.t;if(t&&e===void 0){let t=n!==void 0&&n.length===1;t&&(e=r.get(n)),e===void 0&&((this.o=e=new CSSStyleSheet).replaceSync(this.cssText),t&&r.set(n,e))}return e}toString(){return this.cssText}},a=e=>new i(typeof e==`string`?e:e+``,void 0,n),o=(e,...t)=>new i(e.length===1?e[0]:t.reduce((t,n,r)=>t+(e=>{if(!0===e._$cssResult$)return e.cssText;if(typeof e==`number`)return e;throw Error(`Value passed to 'css' function must be a 'css' function result: `+e+`. Use 'unsafeCSS' to pass non-literal values, but take care to ensure page security.`)})(n)+e[r+1],e[0]),e,n),s=(n,r)=>{if(t)n.adoptedStyleSheets=r.map(e=>e instanceof CSSStyleSheet?e:e.styleSheet);else for(let t of r){let r=document.createElement(`style`),i=e.litNonce;i!==void 0&&r.setAttribute(`nonce`,i),r.textContent=t.cssText,n.appendChild(r)}},c=t?e=>e:e=>e instanceof CSSStyleSheet?(e=>{let t=``;for(let n of e.cssRules)t+=n.cssText;return a(t)})(e):e,{is:l,defineProperty:u,getOwnPropertyDescriptor:d,getOwnPropertyNames:ee,getOwnPropertySymbols:f,getPrototypeOf:te}=Object,p=globalThis,ne=p.trustedTypes,re=ne?ne.emptyScript:``,ie=p.reactiveElementPolyfillSupport,m=(e,t)=>e,h={toAttribute(e,t){switch(t){case Boolean:e=e?re:null;break;case Object:case Array:e=e==null?e:JSON.stringify(e)}return e},fromAttribute(e,t){let n=e;switch(t){case Boolean:n=e!==null;break;case Number:n=e===null?null:Number(e);break;case Object:case Array:try{n=JSON.parse(e)}catch{n=null}}return n}},g=(e,t)=>!l(e,t),ae={attribute:!0,type:String,converter:h,reflect:!1,useDefault:!1,hasChanged:g};Symbol.metadata??=Symbol(`metadata`),p.litPropertyMetadata??=new WeakMap;var _=class extends HTMLElement{static addInitializer(e){this._$Ei(),(this.l??=[]).push(e)}static get observedAttributes(){return this.finalize(),this._$Eh&&[...this._$Eh.keys()]}static createProperty(e,t=ae){if(t.state&&(t.attribute=!1),this._$Ei(),this.prototype.hasOwnProperty(e)&&((t=Object.create(t)).wrapped=!0),this.elementProperties.set(e,t),!t.noAccessor){let n=Symbol(),r=this.getPropertyDescriptor(e,n,t);r!==void 0&&u(this.prototype,e,r)}}static getPropertyDescriptor(e,t,n){let{get:r,set:i}=d(this.prototype,e)??{get(){return this[t]},set(e){this[t]=e}};return{get:r,set(t){let a=r?.call(this);i?.call(this,t),this.requestUpdate(e,a,n)},configurable:!0,enumerable:!0}}static getPropertyOptions(e){return this.elementProperties.get(e)??ae}static _$Ei(){if(this.hasOwnProperty(m(`elementProperties`)))return;let e=te(this);e.finalize(),e.l!==void 0&&(this.l=[...e.l]),this.elementProperties=new Map(e.elementProperties)}static finalize(){if(this.hasOwnProperty(m(`finalized`)))return;if(this.finalized=!0,this._$Ei(),this.hasOwnProperty(m(`properties`))){let e=this.properties,t=[...ee(e),...f(e)];for(let n of t)this.createProperty(n,e[n])}let e=this[Symbol.metadata];if(e!==null){let t=litPropertyMetadata.get(e);if(t!==void 0)for(let[e,n]of t)this.elementProperties.set(e,n)}this._$Eh=new Map;for(let[e,t]of this.elementProperties){let n=this._$Eu(e,t);n!==void 0&&this._$Eh.set(n,e)}this.elementStyles=this.finalizeStyles(this.styles)}static finalizeStyles(e){let t=[];if(Array.isArray(e)){let n=new Set(e.flat(1/0).reverse());for(let e of n)t.unshift(c(e))}else e!==void 0&&t.push(c(e));return t}static _$Eu(e,t){let n=t.attribute;return!1===n?void 0:typeof n==`string`?n:typeof e==`string`?e.toLowerCase():void 0}constructor(){super(),this._$Ep=void 0,this.isUpdatePending=!1,this.hasUpdated=!1,this._$Em=null,this._$Ev()}_$Ev(){this._$ES=new Promise(e=>this.enableUpdating=e),this._$AL=new Map,this._$E_(),this.requestUpdate(),this.constructor.l?.forEach(e=>e(this))}addController(e){(this._$EO??=new Set).add(e),this.renderRoot!==void 0&&this.isConnected&&e.hostConnected?.()}removeController(e){this._$EO?.delete(e)}_$E_(){let e=new Map,t=this.constructor.elementProperties;for(let n of t.keys())this.hasOwnProperty(n)&&(e.set(n,this[n]),delete this[n]);e.size>0&&(this._$Ep=e)}createRenderRoot(){let e=this.shadowRoot??this.attachShadow(this.constructor.shadowRootOptions);return s(e,this.constructor.elementStyles),e}connectedCallback(){this.renderRoot??=this.createRenderRoot(),this.enableUpdating(!0),this._$EO?.forEach(e=>e.hostConnected?.())}enableUpdating(e){}disconnectedCallback(){this._$EO?.forEach(e=>e.hostDisconnected?.())}attributeChangedCallback(e,t,n){this._$AK(e,n)}_$ET(e,t){let n=this.constructor.elementProperties.get(e),r=this.constructor._$Eu(e,n);if(r!==void 0&&!0===n.reflect){let i=(n.converter?.toAttribute===void 0?h:n.converter).toAttribute(t,n.type);this._$Em=e,i==null?this.removeAttribute(r):this.setAttribute(r,i),this._$Em=null}}_$AK(e,t){let n=this.constructor,r=n._$Eh.get(e);if(r!==void 0&&this._$Em!==r){let e=n.getPropertyOptions(r),i=typeof e.converter==`function`?{fromAttribute:e.converter}:e.converter?.fromAttribute===void 0?h:e.converter;this._$Em=r;let a=i.fromAttribute(t,e.type);this[r]=a??this._$Ej?.get(r)??a,this._$Em=null}}requestUpdate(e,t,n,r=!1,i){if(e!==void 0){let a=this.constructor;if(!1===r&&(i=this[e]),n??=a.getPropertyOptions(e),!((n.hasChanged??g)(i,t)||n.useDefault&&n.reflect&&i===this._$Ej?.get(e)&&!this.hasAttribute(a._$Eu(e,n))))return;this.C(e,t,n)}!1===this.isUpdatePending&&(this._$ES=this._$EP())}C(e,t,{useDefault:n,reflect:r,wrapped:i},a){n&&!(this._$Ej??=new Map).has(e)&&(this._$Ej.set(e,a??t??this[e]),!0!==i||a!==void 0)||(this._$AL.has(e)||(this.hasUpdated||n||(t=void 0),this._$AL.set(e,t)),!0===r&&this._$Em!==e&&(this._$Eq??=new Set).add(e))}async _$EP(){this.isUpdatePending=!0;try{await this._$ES}catch(e){Promise.reject(e)}let e=this.scheduleUpdate();return e!=null&&await e,!this.isUpdatePending}scheduleUpdate(){return this.performUpdate()}performUpdate(){if(!this.isUpdatePending)return;if(!this.hasUpdated){if(this.renderRoot??=this.createRenderRoot(),this._$Ep){for(let[e,t]of this._$Ep)this[e]=t;this._$Ep=void 0}let e=this.constructor.elementProperties;if(e.size>0)for(let[t,n]of e){let{wrapped:e}=n,r=this[t];!0!==e||this._$AL.has(t)||r===void 0||this.C(t,void 0,n,r)}}let e=!1,t=this._$AL;try{e=this.shouldUpdate(t),e?(this.willUpdate(t),this._$EO?.forEach(e=>e.hostUpdate?.()),this.update(t)):this._$EM()}catch(t){throw e=!1,this._$EM(),t}e&&this._$AE(t)}willUpdate(e){}_$AE(e){this._$EO?.forEach(e=>e.hostUpdated?.()),this.hasUpdated||(this.hasUpdated=!0,this.firstUpdated(e)),this.updated(e)}_$EM(){this._$AL=new Map,this.isUpdatePending=!1}get updateComplete(){return this.getUpdateComplete()}getUpdateComplete(){return this._$ES}shouldUpdate(e){return!0}update(e){this._$Eq&&=this._$Eq.forEach(e=>this._$ET(e,this[e])),this._$EM()}updated(e){}firstUpdated(e){}};_.elementStyles=[],_.shadowRootOptions={mode:`open`},_[m(`elementProperties`)]=new Map,_[m(`finalized`)]=new Map,ie?.({ReactiveElement:_}),(p.reactiveElementVersions??=[]).push(`2.1.2`);var v=globalThis,oe=e=>e,y=v.trustedTypes,se=y?y.createPolicy(`lit-html`,{createHTML:e=>e}):void 0,ce=`$lit$`,b=`lit$${Math.random().toFixed(9).slice(2)}$`,le=`?`+b,ue=`<${le}>`,x=document,S=()=>x.createComment(``),C=e=>e===null||typeof e!=`object`&&typeof e!=`function`,w=Array.isArray,de=e=>w(e)||typeof e?.[Symbol.iterator]==`function`,T=`[ 	
\f\r]`,E=/<(?:(!--|\/[^a-zA-Z])|(\/?[a-zA-Z][^>\s]*)|(\/?$))/g,fe=/-->/g,pe=/>/g,D=RegExp(`>|${T}(?:([^\\s"'>=/]+)(${T}*=${T}*(?:[^ \t\n\f\r"'\`<>=]|("|')|))|$)`,`g`),me=/'/g,he=/"/g,ge=/^(?:script|style|textarea|title)$/i,O=(e=>(t,...n)=>({_$litType$:e,strings:t,values:n}))(1),k=Symbol.for(`lit-noChange`),A=Symbol.for(`lit-nothing`),_e=new WeakMap,j=x.createTreeWalker(x,129);function ve(e,t){if(!w(e)||!e.hasOwnProperty(`raw`))throw Error(`invalid template strings array`);return se===void 0?t:se.createHTML(t)}var ye=(e,t)=>{let n=e.length-1,r=[],i,a=t===2?`<svg>`:t===3?`<math>`:``,o=E;for(let t=0;t<n;t++){let n=e[t],s,c,l=-1,u=0;for(;u<n.length&&(o.lastIndex=u,c=o.exec(n),c!==null);)u=o.lastIndex,o===E?c[1]===`!--`?o=fe:c[1]===void 0?c[2]===void 0?c[3]!==void 0&&(o=D):(ge.test(c[2])&&(i=RegExp(`</`+c[2],`g`)),o=D):o=pe:o===D?c[0]===`>`?(o=i??E,l=-1):c[1]===void 0?l=-2:(l=o.lastIndex-c[2].length,s=c[1],o=c[3]===void 0?D:c[3]===`"`?he:me):o===he||o===me?o=D:o===fe||o===pe?o=E:(o=D,i=void 0);let d=o===D&&e[t+1].startsWith(`/>`)?` `:``;a+=o===E?n+ue:l>=0?(r.push(s),n.slice(0,l)+ce+n.slice(l)+b+d):n+b+(l===-2?t:d)}return[ve(e,a+(e[n]||`<?>`)+(t===2?`</svg>`:t===3?`</math>`:``)),r]},M=class e{constructor({strings:t,_$litType$:n},r){let i;this.parts=[];let a=0,o=0,s=t.length-1,c=this.parts,[l,u]=ye(t,n);if(this.el=e.createElement(l,r),j.currentNode=this.el.content,n===2||n===3){let e=this.el.content.firstChild;e.replaceWith(...e.childNodes)}for(;(i=j.nextNode())!==null&&c.length<s;){if(i.nodeType===1){if(i.hasAttributes())for(let e of i.getAttributeNames())if(e.endsWith(ce)){let t=u[o++],n=i.getAttribute(e).split(b),r=/([.?@])?(.*)/.exec(t);c.push({type:1,index:a,name:r[2],strings:n,ctor:r[1]===`.`?xe:r[1]===`?`?Se:r[1]===`@`?Ce:F}),i.removeAttribute(e)}else e.startsWith(b)&&(c.push({type:6,index:a}),i.removeAttribute(e));if(ge.test(i.tagName)){let e=i.textContent.split(b),t=e.length-1;if(t>0){i.textContent=y?y.emptyScript:``;for(let n=0;n<t;n++)i.append(e[n],S()),j.nextNode(),c.push({type:2,index:++a});i.append(e[t],S())}}}else if(i.nodeType===8){if(i.data===le)c.push({type:2,index:a});else{let e=-1;for(;(e=i.data.indexOf(b,e+1))!==-1;)c.push({type:7,index:a}),e+=b.length-1}}a++}}static createElement(e,t){let n=x.createElement(`template`);return n.innerHTML=e,n}};function N(e,t,n=e,r){if(t===k)return t;let i=r===void 0?n._$Cl:n._$Co?.[r],a=C(t)?void 0:t._$litDirective$;return i?.constructor!==a&&(i?._$AO?.(!1),a===void 0?i=void 0:(i=new a(e),i._$AT(e,n,r)),r===void 0?n._$Cl=i:(n._$Co??=[])[r]=i),i!==void 0&&(t=N(e,i._$AS(e,t.values),i,r)),t}var be=class{constructor(e,t){this._$AV=[],this._$AN=void 0,this._$AD=e,this._$AM=t}get parentNode(){return this._$AM.parentNode}get _$AU(){return this._$AM._$AU}u(e){let{el:{content:t},parts:n}=this._$AD,r=(e?.creationScope??x).importNode(t,!0);j.currentNode=r;let i=j.nextNode(),a=0,o=0,s=n[0];for(;s!==void 0;){if(a===s.index){let t;s.type===2?t=new P(i,i.nextSibling,this,e):s.type===1?t=new s.ctor(i,s.name,s.strings,this,e):s.type===6&&(t=new we(i,this,e)),this._$AV.push(t),s=n[++o]}a!==s?.index&&(i=j.nextNode(),a++)}return j.currentNode=x,r}p(e){let t=0;for(let n of this._$AV)n!==void 0&&(n.strings===void 0?n._$AI(e[t]):(n._$AI(e,n,t),t+=n.strings.length-2)),t++}},P=class e{get _$AU(){return this._$AM?._$AU??this._$Cv}constructor(e,t,n,r){this.type=2,this._$AH=A,this._$AN=void 0,this._$AA=e,this._$AB=t,this._$AM=n,this.options=r,this._$Cv=r?.isConnected??!0}get parentNode(){let e=this._$AA.parentNode,t=this._$AM;return t!==void 0&&e?.nodeType===11&&(e=t.parentNode),e}get startNode(){return this._$AA}get endNode(){return this._$AB}_$AI(e,t=this){e=N(this,e,t),C(e)?e===A||e==null||e===``?(this._$AH!==A&&this._$AR(),this._$AH=A):e!==this._$AH&&e!==k&&this._(e):e._$litType$===void 0?e.nodeType===void 0?de(e)?this.k(e):this._(e):this.T(e):this.$(e)}O(e){return this._$AA.parentNode.insertBefore(e,this._$AB)}T(e){this._$AH!==e&&(this._$AR(),this._$AH=this.O(e))}_(e){this._$AH!==A&&C(this._$AH)?this._$AA.nextSibling.data=e:this.T(x.createTextNode(e)),this._$AH=e}$(e){let{values:t,_$litType$:n}=e,r=typeof n==`number`?this._$AC(e):(n.el===void 0&&(n.el=M.createElement(ve(n.h,n.h[0]),this.options)),n);if(this._$AH?._$AD===r)this._$AH.p(t);else{let e=new be(r,this),n=e.u(this.options);e.p(t),this.T(n),this._$AH=e}}_$AC(e){let t=_e.get(e.strings);return t===void 0&&_e.set(e.strings,t=new M(e)),t}k(t){w(this._$AH)||(this._$AH=[],this._$AR());let n=this._$AH,r,i=0;for(let a of t)i===n.length?n.push(r=new e(this.O(S()),this.O(S()),this,this.options)):r=n[i],r._$AI(a),i++;i<n.length&&(this._$AR(r&&r._$AB.nextSibling,i),n.length=i)}_$AR(e=this._$AA.nextSibling,t){for(this._$AP?.(!1,!0,t);e!==this._$AB;){let t=oe(e).nextSibling;oe(e).remove(),e=t}}setConnected(e){this._$AM===void 0&&(this._$Cv=e,this._$AP?.(e))}},F=class{get tagName(){return this.element.tagName}get _$AU(){return this._$AM._$AU}constructor(e,t,n,r,i){this.type=1,this._$AH=A,this._$AN=void 0,this.element=e,this.name=t,this._$AM=r,this.options=i,n.length>2||n[0]!==``||n[1]!==``?(this._$AH=Array(n.length-1).fill(new String),this.strings=n):this._$AH=A}_$AI(e,t=this,n,r){let i=this.strings,a=!1;if(i===void 0)e=N(this,e,t,0),a=!C(e)||e!==this._$AH&&e!==k,a&&(this._$AH=e);else{let r=e,o,s;for(e=i[0],o=0;o<i.length-1;o++)s=N(this,r[n+o],t,o),s===k&&(s=this._$AH[o]),a||=!C(s)||s!==this._$AH[o],s===A?e=A:e!==A&&(e+=(s??``)+i[o+1]),this._$AH[o]=s}a&&!r&&this.j(e)}j(e){e===A?this.element.removeAttribute(this.name):this.element.setAttribute(this.name,e??``)}},xe=class extends F{constructor(){super(...arguments),this.type=3}j(e){this.element[this.name]=e===A?void 0:e}},Se=class extends F{constructor(){super(...arguments),this.type=4}j(e){this.element.toggleAttribute(this.name,!!e&&e!==A)}},Ce=class extends F{constructor(e,t,n,r,i){super(e,t,n,r,i),this.type=5}_$AI(e,t=this){if((e=N(this,e,t,0)??A)===k)return;let n=this._$AH,r=e===A&&n!==A||e.capture!==n.capture||e.once!==n.once||e.passive!==n.passive,i=e!==A&&(n===A||r);r&&this.element.removeEventListener(this.name,this,n),i&&this.element.addEventListener(this.name,this,e),this._$AH=e}handleEvent(e){typeof this._$AH==`function`?this._$AH.call(this.options?.host??this.element,e):this._$AH.handleEvent(e)}},we=class{constructor(e,t,n){this.element=e,this.type=6,this._$AN=void 0,this._$AM=t,this.options=n}get _$AU(){return this._$AM._$AU}_$AI(e){N(this,e)}};(0,v.litHtmlPolyfillSupport)?.(M,P),(v.litHtmlVersions??=[]).push(`3.3.3`);var Te=(e,t,n)=>{let r=n?.renderBefore??t,i=r._$litPart$;if(i===void 0){let e=n?.renderBefore??null;r._$litPart$=i=new P(t.insertBefore(S(),e),e,void 0,n??{})}return i._$AI(e),i},I=globalThis,L=class extends _{constructor(){super(...arguments),this.renderOptions={host:this},this._$Do=void 0}createRenderRoot(){let e=super.createRenderRoot();return this.renderOptions.renderBefore??=e.firstChild,e}update(e){let t=this.render();this.hasUpdated||(this.renderOptions.isConnected=this.isConnected),super.update(e),this._$Do=Te(t,this.renderRoot,this.renderOptions)}connectedCallback(){super.connectedCallback(),this._$Do?.setConnected(!0)}disconnectedCallback(){super.disconnectedCallback(),this._$Do?.setConnected(!1)}render(){return k}};L._$litElement$=!0,L.finalized=!0,I.litElementHydrateSupport?.({LitElement:L}),(0,I.litElementPolyfillSupport)?.({LitElement:L}),(I.litElementVersions??=[]).push(`4.2.2`);var Ee={attribute:!0,type:String,converter:h,reflect:!1,hasChanged:g},De=(e=Ee,t,n)=>{let{kind:r,metadata:i}=n,a=globalThis.litPropertyMetadata.get(i);if(a===void 0&&globalThis.litPropertyMetadata.set(i,a=new Map),r===`setter`&&((e=Object.create(e)).wrapped=!0),a.set(n.name,e),r===`accessor`){let{name:r}=n;return{set(n){let i=t.get.call(this);t.set.call(this,n),this.requestUpdate(r,i,e,!0,n)},init(t){return t!==void 0&&this.C(r,void 0,e,t),t}}}if(r===`setter`){let{name:r}=n;return function(n){let i=this[r];t.call(this,n),this.requestUpdate(r,i,e,!0,n)}}throw Error(`Unsupported decorator location: `+r)};function Oe(e){return(t,n)=>typeof n==`object`?De(e,t,n):((e,t,n)=>{let r=t.hasOwnProperty(n);return t.constructor.createProperty(n,e),r?Object.getOwnPropertyDescriptor(t,n):void 0})(e,t,n)}function R(e){return Oe({...e,state:!0,attribute:!1})}var ke=(e,t,n)=>(n.configurable=!0,n.enumerable=!0,Reflect.decorate&&typeof t!=`object`&&Object.defineProperty(e,t,n),n);function Ae(e,t){return(n,r,i)=>{let a=t=>t.renderRoot?.querySelector(e)??null;if(t){let{get:e,set:t}=typeof r==`object`?n:i??(()=>{let e=Symbol();return{get(){return this[e]},set(t){this[e]=t}}})();return ke(n,r,{get(){let n=e.call(this);return n===void 0&&(n=a(this),(n!==null||this.hasUpdated)&&t.call(this,n)),n}})}return ke(n,r,{get(){return a(this)}})}}function z(e){let t=Number.parseInt(e.slice(1),16);return[(t>>16&255)/255,(t>>8&255)/255,(t&255)/255]}var B={diverging:[`#2166ac`,`#4393c3`,`#92c5de`,`#d1e5f0`,`#f7f7f7`,`#fddbc7`,`#f4a582`,`#d6604d`,`#b2182b`].map(z),sequential:[`#440154`,`#472d7b`,`#3b528b`,`#2c728e`,`#21918c`,`#28ae80`,`#5ec962`,`#addc30`,`#fde725`].map(z),colorblind:[`#542788`,`#8073ac`,`#b2abd2`,`#d8daeb`,`#f7f7f7`,`#fee0b6`,`#fdb863`,`#e08214`,`#b35806`].map(z)};function V(e){return e!==`sequential`}function H(e,t){let n=Math.min(1,Math.max(0,t))*(e.length-1),r=Math.min(e.length-2,Math.floor(n)),i=n-r,a=e[r]??[0,0,0],o=e[r+1]??a;return[a[0]+(o[0]-a[0])*i,a[1]+(o[1]-a[1])*i,a[2]+(o[2]-a[2])*i]}function je(e,t){let n;return n=V(e.scale)?t<=e.comfort?.5*((t-e.min)/(e.comfort-e.min)):.5+.5*((t-e.comfort)/(e.max-e.comfort)):(t-e.min)/(e.max-e.min),n=Math.min(1,Math.max(0,n)),e.discrete&&(n=(Math.min(e.steps-1,Math.floor(n*e.steps))+.5)/e.steps),n}function Me(e,t){return H(B[e.scale],je(e,t))}function Ne(e,t){return V(e.scale)?t<=.5?e.min+(e.comfort-e.min)*(t/.5):e.comfort+(e.max-e.comfort)*((t-.5)/.5):e.min+(e.max-e.min)*t}function Pe(e,t){return e===`humidity`?{min:20,max:80,comfort:50}:t===`°F`?{min:61,max:79,comfort:70}:{min:16,max:26,comfort:21}}function Fe(e,t,n){let r=Pe(t,n),i=e.min??r.min,a=e.max??r.max;i<a||(e.min===void 0?i=a-(r.max-r.min):a=i+(r.max-r.min));let o=e.comfort??r.comfort;return o>i&&o<a||(o=(i+a)/2),{scale:e.scale,min:i,max:a,comfort:o,steps:e.steps,discrete:e.discrete}}function Ie(e){let t=e=>Math.round(Math.min(1,Math.max(0,e))*255);return`rgb(${t(e[0])}, ${t(e[1])}, ${t(e[2])})`}function Le(e,t){let n=B[e.scale],r=[];if(e.discrete)for(let t=0;t<e.steps;t+=1){let i=Ie(H(n,(t+.5)/e.steps)),a=(t/e.steps*100).toFixed(2),o=((t+1)/e.steps*100).toFixed(2);r.push(`${i} ${a}%`,`${i} ${o}%`)}else for(let e=0;e<=16;e+=1)r.push(`${Ie(H(n,e/16))} ${(e/16*100).toFixed(2)}%`);let i=e.discrete?e.steps+1:5,a=[];for(let t=0;t<i;t+=1){let n=t/(i-1);a.push({value:Ne(e,n),position:n})}let o=null,s=null;for(let n of t)n!==null&&(n<e.min&&(o===null||n<o)&&(o=n),n>e.max&&(s===null||n>s)&&(s=n));return{gradient:`to right, ${r.join(`, `)}`,ticks:a,below:o,above:s}}var U=`roomcanvas-card`,Re=`RoomCanvas`,ze=`Your home in 3D, coloured by its temperature or humidity.`,Be=`https://github.com/roomcanvas/roomcanvas#readme`,Ve=[`rooms`,`surfaces`,`plain`],He=[`temperature`,`humidity`],Ue=`rooms`,We=`temperature`,Ge=[`diverging`,`sequential`,`colorblind`],Ke=[`hidden`,`faded`,`shown`],qe=`diverging`,Je=`hidden`,Ye=[.3,6],Xe=[2,20],Ze=`roomcanvas-bundle`;function Qe(e){let t=e;if(typeof t!=`object`||!t||typeof t.bundle!=`object`)throw Error(`the integration sent no home bundle.`);let n=t.bundle;if(n.format!==`roomcanvas-bundle`||n.version!==1)throw Error(`the home bundle has format ${JSON.stringify(n.format)} version ${JSON.stringify(n.version)}; this card reads ${Ze} version 1. Update the card or rebuild the bundle.`);for(let e of[`model.glb`,`structure.gltf`])if(typeof t.files?.[e]!=`string`)throw Error(`the home has no ${e}.`);return t}function $e(e,t){let n=e?.code,r=e?.message;return n===`ambiguous_entry`?`there are several RoomCanvas homes; set 'entry' in the card's configuration to the one to show.`:n===`no_entry`?t===void 0?`no RoomCanvas home is set up yet: add the RoomCanvas integration first.`:`there is no RoomCanvas home with entry id '${t}'.`:n===`unknown_command`?`the RoomCanvas integration is not loaded (or too old for this card); restart Home Assistant after installing it.`:typeof r==`string`&&r!==``?`the home could not be loaded (${r}).`:e instanceof Error?`the home could not be loaded (${e.message}).`:`the home could not be loaded.`}function et(e,t){return e===`humidity`?`%`:t.config.unit_system.temperature===`°F`?`°F`:`°C`}function W(e){if(e===void 0||e.state===``||e.state===`unavailable`||e.state===`unknown`)return null;let t=Number(e.state);return Number.isFinite(t)?t:null}function tt(e,t,n){let r={};for(let i of e.bundle.rooms){let a=e.rooms[i.id]?.[n];r[i.id]=a===void 0?null:W(t[a])}return r}function nt(e,t,n,r){let i={};for(let a of e.bundle.sensors){let o=e.sensors[a.sensor]?.[n],s=o===void 0?void 0:t[o],c=W(s),l=!1;if(s!==void 0&&e.stale_after_s!==null){let t=Date.parse(s.last_updated);l=Number.isFinite(t)&&r-t>e.stale_after_s*1e3}i[a.sensor]={value:c,unusable:c===null||l}}return i}function G(e,t,n=`en`){if(e===null)return`–`;let r=t===`%`?0:1,i=new Intl.NumberFormat(n,{minimumFractionDigits:r,maximumFractionDigits:r}).format(e);return t===`%`?`${i} %`:`${i} ${t}`}function rt(e){let t=e;return typeof t==`object`&&!!t&&t.format===`roomcanvas-distance-atlas`&&t.version===1&&t.encoding===`x-delta-u16`&&t.grid?.axis_order===`zyx`&&t.tiles?.slice_axis===`z`}var K=new Map,it=4;async function at(e,t){let n;try{n=await e.callWS(t===void 0?{type:`roomcanvas/home`}:{type:`roomcanvas/home`,entry_id:t})}catch(e){throw Error($e(e,t),{cause:e})}return Qe(n)}async function ot(e,t,n,r){let i=K.get(n);if(i!==void 0)return r(i.byteLength),i;let a;try{a=await e.fetchWithAuth(n)}catch(e){throw Error(`${t} could not be fetched (${e instanceof Error?e.message:String(e)}).`,{cause:e})}if(!a.ok)throw Error(`${t} could not be fetched (HTTP ${a.status}).`);let o;if(a.body===null)o=await a.arrayBuffer(),r(o.byteLength);else{let e=a.body.getReader(),t=[],n=0;for(;;){let{done:i,value:a}=await e.read();if(i)break;t.push(a),n+=a.byteLength,r(a.byteLength)}let i=new Uint8Array(n),s=0;for(let e of t)i.set(e,s),s+=e.byteLength;o=i.buffer}return K.size>=it&&K.clear(),K.set(n,o),o}async function st(e,t,n,r=[]){let i=[`model.glb`,`structure.gltf`,...r],a=i.reduce((e,n)=>e+(t.bundle.files[n]?.size??0),0),o=0;n(0,a);let s=e=>{o+=e,n(Math.min(o,a),a)},[c,l,...u]=await Promise.all(i.map(n=>{let r=t.files[n];if(r===void 0)throw Error(`the home has no ${n}.`);return ot(e,n,r,s)}));if(c===void 0||l===void 0)throw Error(`the home has no model.`);let d={};return r.forEach((e,t)=>{let n=u[t];n!==void 0&&(d[e]=n)}),{home:t,model:c,structure:l,distanceImages:d}}var ct=[`name`,`position`,`target`],q=`RoomCanvas card:`;function lt(e){return typeof e==`object`&&!!e&&!Array.isArray(e)}function ut(e,t){if(!Array.isArray(e)||e.length!==3||!e.every(e=>typeof e==`number`&&Number.isFinite(e)))throw Error(`${q} '${t}' must be a list of three numbers [x, y, z] in metres (got ${JSON.stringify(e)}).`);return[e[0],e[1],e[2]]}function dt(e){if(e===void 0)return[];if(!Array.isArray(e))throw Error(`${q} 'views' must be a list of views, each with 'name', 'position' and 'target' (got ${JSON.stringify(e)}).`);if(e.length>20)throw Error(`${q} 'views' may hold at most 20 views (got ${e.length}).`);let t=new Set;return e.map((e,n)=>{let r=`views[${n}]`;if(!lt(e))throw Error(`${q} '${r}' must be a mapping with 'name', 'position' and 'target' (got ${JSON.stringify(e)}).`);let i=Object.keys(e).filter(e=>!ct.includes(e));if(i.length>0)throw Error(`${q} '${r}' has unknown key${i.length>1?`s`:``} ${i.map(e=>`'${e}'`).join(`, `)}; allowed keys are 'name', 'position', 'target'.`);let a=e.name;if(typeof a!=`string`||a.trim()===``)throw Error(`${q} '${r}.name' must be a non-empty string.`);if(t.has(a))throw Error(`${q} '${r}.name' repeats the view name '${a}'.`);t.add(a);let o=ut(e.position,`${r}.position`),s=ut(e.target,`${r}.target`);if(Math.hypot(o[0]-s[0],o[1]-s[1],o[2]-s[2])<.01)throw Error(`${q} '${r}': 'position' and 'target' must not be the same point.`);return{name:a,position:o,target:s}})}function ft(e,t){if(e!==void 0){if(typeof e!=`string`||e.trim()===``)throw Error(`${q} 'view' must be the name of one of 'views' (got ${JSON.stringify(e)}).`);if(!t.some(t=>t.name===e)){let n=t.map(e=>`'${e.name}'`).join(`, `);throw Error(`${q} 'view' must be the name of one of 'views'`+(t.length===0?`, but there are no views`:` (${n})`)+` (got ${JSON.stringify(e)}).`)}return e}}function J(e){return[pt(e[0]),pt(e[1]),pt(e[2])]}function pt(e){let t=Math.round(e*1e3)/1e3;return Object.is(t,-0)?0:t}function mt(e){return/^[A-Za-z0-9][A-Za-z0-9 _.()/-]*$/.test(e)&&!/^(true|false|null|yes|no|on|off|~)$/i.test(e)&&!/^[-+.\d]/.test(e)&&!e.endsWith(` `)?e:JSON.stringify(e)}function ht(e){let t=e=>`[${J(e).join(`, `)}]`;return`- name: ${mt(e.name)}\n  position: ${t(e.position)}\n  target: ${t(e.target)}\n`}function gt(e){for(let t=1;;t+=1){let n=`View ${t}`;if(!e.includes(n))return n}}function _t(e){return`roomcanvas-card.views.${e}`}var vt=class{constructor(e,t){this.storage=e,this.entryId=t}list(){let e;try{e=this.storage?.getItem(_t(this.entryId))??null}catch{return[]}if(e===null)return[];try{return dt(JSON.parse(e))}catch{return[]}}save(e,t,n=[]){let r=this.list();if(r.length>=20)return;let i={name:gt([...n,...r.map(e=>e.name)]),position:J(e),target:J(t)};return this.write([...r,i])?i:void 0}remove(e){let t=this.list(),n=t.filter(t=>t.name!==e);n.length!==t.length&&this.write(n)}write(e){try{return e.length===0?this.storage?.removeItem(_t(this.entryId)):this.storage?.setItem(_t(this.entryId),JSON.stringify(e)),this.storage!==void 0}catch{return!1}}},yt=[`type`,`entry`,`title`,`mode`,`quantity`,`scale`,`min`,`max`,`comfort`,`steps`,`discrete`,`wall_height`,`ceiling`,`labels`,`sensors`,`views`,`view`],bt=[`grid_options`,`layout_options`,`view_layout`,`visibility`],xt=`custom:${U}`;function St(e){return typeof e==`object`&&!!e&&!Array.isArray(e)}function Ct(e,t){let n=e[t];if(n!==void 0){if(typeof n!=`string`||n.trim()===``)throw Error(`RoomCanvas card: '${t}' must be a non-empty string.`);return n}}function Y(e,t,n,r){let i=e[t];if(i===void 0)return r;let a=n.find(e=>e===i);if(a===void 0)throw Error(`RoomCanvas card: '${t}' must be one of ${n.map(e=>`'${e}'`).join(`, `)} (got ${JSON.stringify(i)}).`);return a}function X(e,t,n,r=!1){let i=e[t];if(i!==void 0){if(typeof i!=`number`||!Number.isFinite(i)||r&&!Number.isInteger(i))throw Error(`RoomCanvas card: '${t}' must be ${r?`a whole number`:`a number`} (got ${JSON.stringify(i)}).`);if(n!==void 0&&(i<n[0]||i>n[1]))throw Error(`RoomCanvas card: '${t}' must be between ${n[0]} and ${n[1]} (got ${i}).`);return i}}function Z(e,t,n){let r=e[t];if(r===void 0)return n;if(typeof r!=`boolean`)throw Error(`RoomCanvas card: '${t}' must be true or false (got ${JSON.stringify(r)}).`);return r}function wt(e){if(!St(e))throw Error(`RoomCanvas card: the configuration must be a mapping of keys to values.`);let t=Object.keys(e).filter(e=>!yt.includes(e)&&!bt.includes(e));if(t.length>0)throw Error(`RoomCanvas card: unknown key${t.length>1?`s`:``} ${t.map(e=>`'${e}'`).join(`, `)}; allowed keys are ${yt.map(e=>`'${e}'`).join(`, `)}.`);let n=e.type;if(typeof n!=`string`||n===``)throw Error(`RoomCanvas card: 'type' is required (use '${xt}').`);let r=X(e,`min`),i=X(e,`max`),a=X(e,`comfort`);if(r!==void 0&&i!==void 0&&!(r<i))throw Error(`RoomCanvas card: 'min' (${r}) must be below 'max' (${i}).`);if(a!==void 0&&(r!==void 0&&a<=r||i!==void 0&&a>=i))throw Error(`RoomCanvas card: 'comfort' (${a}) must lie between 'min' and 'max'.`);let o=dt(e.views),s=ft(e.view,o);return{type:n,entry:Ct(e,`entry`),title:Ct(e,`title`),mode:Y(e,`mode`,Ve,Ue),quantity:Y(e,`quantity`,He,We),scale:Y(e,`scale`,Ge,qe),min:r,max:i,comfort:a,steps:X(e,`steps`,Xe,!0)??9,discrete:Z(e,`discrete`,!1),wall_height:X(e,`wall_height`,Ye)??1.4,ceiling:Y(e,`ceiling`,Ke,Je),labels:Z(e,`labels`,!0),sensors:Z(e,`sensors`,!0),views:o,view:s}}function Tt(){return{type:xt,mode:Ue,quantity:We}}var Et=`M17,18V5H7V18L12,15.82L17,18M17,3A2,2 0 0,1 19,5V21L12,18L5,21V5C5,3.89 5.9,3 7,3H17M11,7H13V9H15V11H13V13H11V11H9V9H11V7Z`,Dt=`M19,21H8V7H19M19,5H8A2,2 0 0,0 6,7V21A2,2 0 0,0 8,23H19A2,2 0 0,0 21,21V7A2,2 0 0,0 19,5M16,1H4A2,2 0 0,0 2,3V17H4V3H16V1Z`,Ot=e=>O`<svg viewBox="0 0 24 24" aria-hidden="true"><path d=${e} fill="currentColor" /></svg>`;function kt(e,t,n,r){return O`${e.length+t.length===0?A:O`<div class="views" role="toolbar" aria-label="Camera views">
          ${e.map(e=>O`<button
                type="button"
                class="view-chip"
                @click=${()=>{r.select(e)}}
              >
                ${e.name}
              </button>`)}
          ${t.map(e=>O`<span class="view-chip saved">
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
                  ${Ot(Dt)}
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
          ${n===void 0?A:O`<span class="view-notice">${n}</span>`}
        </div>`}
    <button
      class="save-view"
      type="button"
      title="Save this view"
      aria-label="Save this view"
      @click=${r.save}
    >
      ${Ot(Et)}
    </button>`}function At(e,t){return O`<div class="view-yaml" role="dialog" aria-label="View as YAML">
    <textarea readonly rows="3" .value=${e} @focus=${jt}></textarea>
    <button type="button" @click=${t}>Close</button>
  </div>`}function jt(e){e.target.select()}var Mt=o`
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
  .save-view {
    position: absolute;
    top: 52px;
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
`,Nt=80,Pt=96;function Ft(e,t,n,r){let i=e.y<Pt,a=Math.min(Math.max(e.x,Nt),Math.max(Nt,t-Nt));return O`<div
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
        ${e.entityId===void 0?null:O`<button type="button" class="point-details" @click=${n}>Details</button>`}
        <button type="button" class="point-close" aria-label="Close" @click=${r}>×</button>
      </div>
    </div>`}var It=o`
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
`;function Lt(e,t=window){let n=t.customCards??=[];n.some(t=>t.type===e.type)||n.push(e)}async function Rt(e,t,n=()=>customElements){let r=()=>{let r=n();r.get(e)||r.define(e,t)};r(),await n().whenDefined(`home-assistant`),r()}var zt;function Bt(){try{return document.createElement(`canvas`).getContext(`webgl2`)}catch{return null}}function Vt(){if(zt===void 0){let e=Bt();zt=e!==null,e?.getExtension(`WEBGL_lose_context`)?.loseContext()}return zt}function Q(e,t,n,r){var i=arguments.length,a=i<3?t:r===null?r=Object.getOwnPropertyDescriptor(t,n):r,o;if(typeof Reflect==`object`&&typeof Reflect.decorate==`function`)a=Reflect.decorate(e,t,n,r);else for(var s=e.length-1;s>=0;s--)(o=e[s])&&(a=(i<3?o(a):i>3?o(t,n,a):o(t,n))||a);return i>3&&a&&Object.defineProperty(t,n,a),a}var Ht=[.74,.74,.74],Ut=[.96,.96,.96],Wt=6,$=class extends L{constructor(...e){super(...e),this.sceneStatus={kind:`idle`},this.savedViews=[],this.sceneGeneration=0,this.sceneKey=``,this.themeKey=``,this.surfacesShown=!1,this.onScreen=!1,this.renderPending=!1,this.hoverPoint=null,this.onVisibilityChange=()=>{document.visibilityState===`visible`&&this.renderPending&&this.requestRender()},this.onContextLost=e=>{e.preventDefault(),this.sceneStatus.kind===`ready`&&(this.sceneStatus={kind:`context-lost`})},this.onContextRestored=()=>{this.sceneStatus.kind===`context-lost`&&(this.sceneStatus={kind:`ready`},this.scene?.contextRestored(),this.requestRender())},this.onResetView=()=>{this.closeBubble();let e=this.config?.views.find(e=>e.name===this.config?.view);(e===void 0?this.scene?.resetView():this.scene?.setView(e,!0))===!0&&this.requestRender()},this.viewHandlers={select:e=>{this.closeBubble(),this.scene?.setView(e,!0)&&this.requestRender()},save:()=>{let e=this.scene?.cameraPose;if(e===void 0||this.viewStore===void 0)return;let t=this.config?.views.map(e=>e.name)??[],n=this.viewStore.save(e.position,e.target,t);this.savedViews=this.viewStore.list(),this.showViewNotice(n===void 0?`This browser cannot keep views`:`Saved ${n.name}`)},copy:e=>{let t=ht(e),n=navigator.clipboard;n===void 0?this.viewYamlText=t:n.writeText(t).then(()=>{this.showViewNotice(`Copied ${e.name} as YAML`)},()=>{this.viewYamlText=t})},remove:e=>{this.viewStore?.remove(e.name),this.savedViews=this.viewStore?.list()??[]}},this.onPointerDown=e=>{this.pointerDown={x:e.clientX,y:e.clientY,id:e.pointerId}},this.onPointerUp=e=>{let t=this.pointerDown;if(this.pointerDown=void 0,t?.id!==e.pointerId||Math.hypot(e.clientX-t.x,e.clientY-t.y)>Wt)return;let n=this.scene,r=this.config?.quantity;if(n===void 0||r===void 0)return;let i=n.canvas.getBoundingClientRect(),a=e.clientX-i.left,o=e.clientY-i.top;if(this.surfacesShown){this.openBubble(a,o);return}let s=n.roomAt(a,o);if(s===null)return;let c=this.home?.rooms[s]?.[r];c!==void 0&&this.dispatchEvent(new CustomEvent(`hass-more-info`,{detail:{entityId:c},bubbles:!0,composed:!0}))},this.closeBubble=()=>{this.bubble!==void 0&&(this.bubble=void 0)},this.onBubbleDetails=()=>{let e=this.bubble?.entityId;e!==void 0&&this.dispatchEvent(new CustomEvent(`hass-more-info`,{detail:{entityId:e},bubbles:!0,composed:!0}))},this.onKeyDown=e=>{e.key===`Escape`&&this.closeBubble()},this.onDocumentPointerDown=e=>{this.bubble!==void 0&&!e.composedPath().includes(this)&&this.closeBubble()},this.onPointerMove=e=>{if(e.pointerType!==`mouse`||e.buttons!==0)return;let t=e.currentTarget.getBoundingClientRect();this.hoverPoint={x:e.clientX-t.left,y:e.clientY-t.top},this.hoverRequest??=requestAnimationFrame(()=>{this.hoverRequest=void 0,this.updateHover()})},this.onPointerLeave=()=>{this.hoverPoint=null,this.updateHover()}}setConfig(e){this.config=wt(e)}getCardSize(){return 6}getGridOptions(){return{columns:12,rows:6,min_columns:6,min_rows:4}}static getStubConfig(){return Tt()}static async getConfigElement(){return await import(`./chunks/roomcanvas-card-editor-adDKDbk0.js`),document.createElement(`roomcanvas-card-editor`)}get sceneForTesting(){let e=this.scene;if(e!==void 0)return{project:t=>e.project(t),visibleFloorPoints:t=>e.visibleFloorPoints(t),get memory(){return e.memory},get frameInfo(){return e.frameInfo},values:this.sceneValues,timeFrames:t=>e.timeFrames(t)}}connectedCallback(){super.connectedCallback(),document.addEventListener(`visibilitychange`,this.onVisibilityChange),document.addEventListener(`keydown`,this.onKeyDown),document.addEventListener(`pointerdown`,this.onDocumentPointerDown),this.sceneStatus.kind===`idle`&&this.requestUpdate()}disconnectedCallback(){super.disconnectedCallback(),document.removeEventListener(`visibilitychange`,this.onVisibilityChange),document.removeEventListener(`keydown`,this.onKeyDown),document.removeEventListener(`pointerdown`,this.onDocumentPointerDown),this.teardownScene()}updated(e){if(this.config===void 0||this.hass===void 0||!this.isConnected)return;let t=Kt(this.config);if(this.sceneStatus.kind!==`idle`&&t!==this.sceneKey&&this.teardownScene(),this.sceneStatus.kind===`idle`){this.sceneKey=t,this.startScene();return}let n=e.get(`hass`);e.has(`hass`)&&n?.themes!==this.hass.themes&&this.applyTheme(),(e.has(`hass`)||e.has(`config`))&&this.pushValues()}render(){let e=this.config,t=this.sceneStatus.kind===`ready`;return O`
      <ha-card>
        ${e?.title?O`<h1 class="title">${e.title}</h1>`:A}
        <div class="stage">
          ${t?O`<button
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
                </button>`:A}
          ${t?kt(e?.views??[],this.savedViews,this.viewNotice,this.viewHandlers):A}
          ${t&&this.viewYamlText!==void 0?At(this.viewYamlText,()=>{this.viewYamlText=void 0}):A}
          ${t&&this.bubble!==void 0?Ft(this.bubble,this.stage?.clientWidth??0,this.onBubbleDetails,this.closeBubble):A}
        </div>
        ${this.renderLegend()} ${this.renderStatus()}
      </ha-card>
    `}scaleSpec(){if(this.config===void 0||this.hass===void 0)return;let e=et(this.config.quantity,this.hass);return{spec:Fe(this.config,this.config.quantity,e),unit:e}}renderLegend(){let e=this.config,t=this.home,n=this.scaleSpec();if(e===void 0||t===void 0||n===void 0||e.mode===`plain`||this.sceneStatus.kind!==`ready`)return A;let r=this.hass===void 0?[]:Object.values(tt(t,this.hass.states,e.quantity)),i=Le(n.spec,r),a=this.hass?.language??`en`,o=n.unit===`%`?0:+!Number.isInteger(i.ticks[1]?.value??0),s=new Intl.NumberFormat(a,{maximumFractionDigits:o}),c=e.quantity===`humidity`?`Humidity`:`Temperature`;return O`<div class="legend" aria-label="${c} colour scale">
      <span class="legend-title">${c} (${n.unit})</span>
      ${i.below===null?A:O`<span class="out below" title="Below the scale"
              >◀ ${G(i.below,n.unit,a)}</span
            >`}
      <div class="legend-scale">
        <div class="legend-bar" style="background: linear-gradient(${i.gradient})"></div>
        <div class="legend-ticks">
          ${i.ticks.map(e=>O`<span style="left: ${(e.position*100).toFixed(2)}%"
                >${s.format(e.value)}</span
              >`)}
        </div>
      </div>
      ${i.above===null?A:O`<span class="out above" title="Above the scale"
              >${G(i.above,n.unit,a)} ▶</span
            >`}
    </div>`}renderStatus(){let e=this.sceneStatus;switch(e.kind){case`no-webgl2`:return O`<p class="message" role="alert">
          This browser cannot show the 3D view: WebGL2 is not available. Turn on hardware
          acceleration, or open the dashboard in a current browser.
        </p>`;case`failed`:return O`<p class="message" role="alert">
          The 3D view could not start: ${e.message}
        </p>`;case`context-lost`:return O`<p class="status">
          The graphics context was lost; waiting for the browser to restore it…
        </p>`;case`idle`:return O`<p class="status">Loading the 3D view…</p>`;case`loading`:{let t=e.total>0?e.loaded/e.total:0;return O`<div
            class="progress"
            role="progressbar"
            aria-valuemin="0"
            aria-valuemax="100"
            aria-valuenow=${Math.round(t*100)}
          >
            <div class="progress-bar" style="width: ${(t*100).toFixed(1)}%"></div>
          </div>
          <p class="status">Loading the home… ${Math.round(t*100)} %</p>`}case`ready`:return this.config?.mode===`surfaces`&&!this.surfacesShown?O`<p class="status">
            Colouring the surfaces needs the home's distance volumes, which its bundle does not have
            yet; showing the room means.
          </p>`:A}}async startScene(){let e=this.hass,t=this.config;if(e===void 0||t===void 0)return;if(!Vt()){this.sceneStatus={kind:`no-webgl2`};return}this.sceneStatus={kind:`loading`,loaded:0,total:0};let n=this.sceneGeneration,r;try{let i=import(`./chunks/home-scene-DGH19jK0.js`),a=await at(e,t.entry);if(n!==this.sceneGeneration)return;let o=a.bundle.distance_volumes,s=t.mode===`surfaces`&&rt(o)?o:void 0,c=await st(e,a,(e,t)=>{n===this.sceneGeneration&&this.sceneStatus.kind===`loading`&&(this.sceneStatus={kind:`loading`,loaded:e,total:t})},s?.images.map(e=>e.file)??[]);this.surfacesShown=s!==void 0;let{HomeScene:l}=await i;if(n!==this.sceneGeneration)return;if(r=new l,await r.load({bundle:a.bundle,model:c.model,structure:c.structure,...s===void 0?{}:{distances:{spec:s,images:c.distanceImages,power:a.idw_power}}},{wallHeight:t.wall_height,ceiling:t.ceiling,labels:t.labels,sensors:t.sensors}),n!==this.sceneGeneration){r.dispose();return}this.home=a}catch(e){if(r?.dispose(),n!==this.sceneGeneration)return;this.sceneStatus={kind:`failed`,message:e instanceof Error?e.message:String(e)};return}this.scene=r,this.stage?.prepend(r.canvas),r.canvas.addEventListener(`webglcontextlost`,this.onContextLost),r.canvas.addEventListener(`webglcontextrestored`,this.onContextRestored),r.canvas.addEventListener(`pointerdown`,this.onPointerDown),r.canvas.addEventListener(`pointerup`,this.onPointerUp),r.canvas.addEventListener(`pointermove`,this.onPointerMove),r.canvas.addEventListener(`pointerleave`,this.onPointerLeave),r.enableControls(()=>{this.closeBubble(),this.requestRender()}),this.viewStore=new vt(Gt(),this.home.entry_id),this.savedViews=this.viewStore.list();let i=t.views.find(e=>e.name===t.view);i!==void 0&&r.setView(i,!1),this.observeStage(),this.applyTheme(),this.sceneValues=void 0,this.pushValues(),this.sceneStatus={kind:`ready`}}teardownScene(){this.sceneGeneration+=1,this.intersectionObserver?.disconnect(),this.resizeObserver?.disconnect(),this.intersectionObserver=void 0,this.resizeObserver=void 0,this.frameRequest!==void 0&&cancelAnimationFrame(this.frameRequest),this.hoverRequest!==void 0&&cancelAnimationFrame(this.hoverRequest),this.frameRequest=void 0,this.hoverRequest=void 0,this.renderPending=!1,this.onScreen=!1;let e=this.scene;if(e!==void 0){let t=e.canvas;t.removeEventListener(`webglcontextlost`,this.onContextLost),t.removeEventListener(`webglcontextrestored`,this.onContextRestored),t.removeEventListener(`pointerdown`,this.onPointerDown),t.removeEventListener(`pointerup`,this.onPointerUp),t.removeEventListener(`pointermove`,this.onPointerMove),t.removeEventListener(`pointerleave`,this.onPointerLeave),t.remove(),e.dispose(),this.scene=void 0}this.sceneValues=void 0,this.surfacesShown=!1,this.bubble=void 0,this.viewYamlText=void 0,this.themeKey=``,this.home=void 0,this.sceneStatus={kind:`idle`}}pushValues(){let e=this.scene,t=this.home,n=this.config,r=this.hass,i=this.scaleSpec();if(e===void 0||t===void 0||n===void 0||r===void 0||i===void 0)return;let a=tt(t,r.states,n.quantity),o=n.mode!==`plain`,s=o&&!this.surfacesShown,c={};for(let e of t.bundle.rooms){let t=a[e.id]??null,n=t===null?Ht:o?Me(i.spec,t):null;c[e.id]={name:e.name,value:G(t,i.unit,r.language),colour:s||this.surfacesShown&&t!==null?n:null}}let l={},u=nt(t,r.states,n.quantity,Date.now());for(let[e,t]of Object.entries(u))l[e]=t.unusable||t.value===null?null:o?Me(i.spec,t.value):Ut;let d={rooms:c,sensors:l};if(this.surfacesShown){let e={};for(let[t,n]of Object.entries(u))e[t]=n.unusable?null:n.value;let a=t.outdoor[n.quantity];e.outside=a===null?null:W(r.states[a]);let o=Array.from({length:256},(e,t)=>H(B[i.spec.scale],t/255));d.surfaces={sources:e,scale:i.spec,diverging:V(i.spec.scale),ramp:o,power:t.idw_power}}let ee=this.sceneValues;this.sceneValues=d;let f={};for(let[e,t]of Object.entries(c)){let n=ee?.rooms[e];(n?.value!==t.value||n.name!==t.name||n.colour?.join()!==t.colour?.join())&&(f[e]=t)}let te=d.surfaces===void 0?{rooms:f,sensors:l}:{rooms:f,sensors:l,surfaces:d.surfaces};e.update(te)&&this.requestRender(),this.refreshBubble()}observeStage(){let e=this.stage;e!==null&&(this.resizeObserver=new ResizeObserver(()=>{this.scene?.resize(e.clientWidth,e.clientHeight)&&(this.closeBubble(),this.requestRender(!0))}),this.resizeObserver.observe(e),this.intersectionObserver=new IntersectionObserver(e=>{this.onScreen=e.some(e=>e.isIntersecting),this.onScreen&&this.renderPending&&this.requestRender()}),this.intersectionObserver.observe(e))}showViewNotice(e){this.viewNotice=e,clearTimeout(this.viewNoticeTimer),this.viewNoticeTimer=window.setTimeout(()=>{this.viewNotice=void 0},2500)}openBubble(e,t){let n=this.scene?.surfacePointAt(e,t)??null;if(n===null){this.closeBubble();return}let r=this.config?.quantity??`temperature`;this.bubble={x:e,y:t,point:n.point,samplePoint:n.samplePoint,room:n.room,roomName:this.home?.bundle.rooms.find(e=>e.id===n.room)?.name??n.room,value:``,entityId:this.home?.rooms[n.room]?.[r]},this.refreshBubble()}refreshBubble(){let e=this.bubble,t=this.scaleSpec();if(e===void 0||this.scene===void 0||t===void 0)return;let n=G(this.scene.surfaceValue(e.samplePoint),t.unit,this.hass?.language??`en`);n!==e.value&&(this.bubble={...e,value:n})}updateHover(){let e=this.scene;if(e===void 0)return;let t=this.hoverPoint,n=t===null?null:e.roomAt(t.x,t.y);e.setHighlight(n)&&this.requestRender(),e.canvas.style.cursor=n===null?``:`pointer`}applyTheme(){let e=this.stage;if(this.scene===void 0||e===null)return;let t=getComputedStyle(e),n={background:t.backgroundColor,foreground:t.color},r=`${n.background}|${n.foreground}`;r!==this.themeKey&&(this.themeKey=r,this.scene.setTheme(n)&&(this.sceneValues=void 0,this.pushValues(),this.requestRender()))}requestRender(e=!1){this.renderPending=!0,this.onScreen&&document.visibilityState===`visible`&&this.sceneStatus.kind!==`context-lost`&&(e?this.drawFrame():this.frameRequest??=requestAnimationFrame(()=>{this.frameRequest=void 0,this.drawFrame()}))}drawFrame(){if(this.scene===void 0||!this.renderPending)return;this.renderPending=!1;let e=this.scene.render();this.dispatchEvent(new Event(`roomcanvas-rendered`)),e&&this.requestRender()}static{this.styles=o`
    ${It}
    ${Mt}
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
    .reset {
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
  `}};Q([Oe({attribute:!1})],$.prototype,`hass`,void 0),Q([R()],$.prototype,`config`,void 0),Q([R()],$.prototype,`sceneStatus`,void 0),Q([R()],$.prototype,`home`,void 0),Q([R()],$.prototype,`bubble`,void 0),Q([R()],$.prototype,`savedViews`,void 0),Q([R()],$.prototype,`viewNotice`,void 0),Q([R()],$.prototype,`viewYamlText`,void 0),Q([Ae(`.stage`)],$.prototype,`stage`,void 0);function Gt(){try{return window.localStorage}catch{return}}function Kt(e){return JSON.stringify([e.entry,e.wall_height,e.ceiling,e.labels,e.sensors])}Rt(U,$),Lt({type:U,name:Re,description:ze,preview:!0,documentationURL:Be});export{$ as RoomCanvasCard};