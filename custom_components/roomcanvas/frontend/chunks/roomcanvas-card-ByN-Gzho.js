/*! Includes Lit, Copyright 2017 Google LLC, BSD-3-Clause */
var e=globalThis,t=e.ShadowRoot&&(e.ShadyCSS===void 0||e.ShadyCSS.nativeShadow)&&`adoptedStyleSheets`in Document.prototype&&`replace`in CSSStyleSheet.prototype,n=Symbol(),r=new WeakMap,i=class{constructor(e,t,r){if(this._$cssResult$=!0,r!==n)throw Error("CSSResult is not constructable. Use `unsafeCSS` or `css` instead.");this.cssText=e,this.t=t}get styleSheet(){let e=this.o,n=this.t;if(t&&e===void 0){let t=n!==void 0&&n.length===1;t&&(e=r.get(n)),e===void 0&&((this.o=e=new CSSStyleSheet).replaceSync(this.cssText),t&&r.set(n,e))}return e}toString(){return this.cssText}},a=e=>new i(typeof e==`string`?e:e+``,void 0,n),o=(e,...t)=>new i(e.length===1?e[0]:t.reduce((t,n,r)=>t+(e=>{if(!0===e._$cssResult$)return e.cssText;if(typeof e==`number`)return e;throw Error(`Value passed to 'css' function must be a 'css' function result: `+e+`. Use 'unsafeCSS' to pass non-literal values, but take care to ensure page security.`)})(n)+e[r+1],e[0]),e,n),s=(n,r)=>{if(t)n.adoptedStyleSheets=r.map(e=>e instanceof CSSStyleSheet?e:e.styleSheet);else for(let t of r){let r=document.createElement(`style`),i=e.litNonce;i!==void 0&&r.setAttribute(`nonce`,i),r.textContent=t.cssText,n.appendChild(r)}},c=t?e=>e:e=>e instanceof CSSStyleSheet?(e=>{let t=``;for(let n of e.cssRules)t+=n.cssText;return a(t)})(e):e,{is:l,defineProperty:u,getOwnPropertyDescriptor:d,getOwnPropertyNames:f,getOwnPropertySymbols:p,getPrototypeOf:ee}=Object,m=globalThis,h=m.trustedTypes,te=h?h.emptyScript:``,ne=m.reactiveElementPolyfillSupport,g=(e,t)=>e,_={toAttribute(e,t){switch(t){case Boolean:e=e?te:null;break;case Object:case Array:e=e==null?e:JSON.stringify(e)}return e},fromAttribute(e,t){let n=e;switch(t){case Boolean:n=e!==null;break;case Number:n=e===null?null:Number(e);break;case Object:case Array:try{n=JSON.parse(e)}catch{n=null}}return n}},re=(e,t)=>!l(e,t),ie={attribute:!0,type:String,converter:_,reflect:!1,useDefault:!1,hasChanged:re};Symbol.metadata??=Symbol(`metadata`),m.litPropertyMetadata??=new WeakMap;var v=class extends HTMLElement{static addInitializer(e){this._$Ei(),(this.l??=[]).push(e)}static get observedAttributes(){return this.finalize(),this._$Eh&&[...this._$Eh.keys()]}static createProperty(e,t=ie){if(t.state&&(t.attribute=!1),this._$Ei(),this.prototype.hasOwnProperty(e)&&((t=Object.create(t)).wrapped=!0),this.elementProperties.set(e,t),!t.noAccessor){let n=Symbol(),r=this.getPropertyDescriptor(e,n,t);r!==void 0&&u(this.prototype,e,r)}}static getPropertyDescriptor(e,t,n){let{get:r,set:i}=d(this.prototype,e)??{get(){return this[t]},set(e){this[t]=e}};return{get:r,set(t){let a=r?.call(this);i?.call(this,t),this.requestUpdate(e,a,n)},configurable:!0,enumerable:!0}}static getPropertyOptions(e){return this.elementProperties.get(e)??ie}static _$Ei(){if(this.hasOwnProperty(g(`elementProperties`)))return;let e=ee(this);e.finalize(),e.l!==void 0&&(this.l=[...e.l]),this.elementProperties=new Map(e.elementProperties)}static finalize(){if(this.hasOwnProperty(g(`finalized`)))return;if(this.finalized=!0,this._$Ei(),this.hasOwnProperty(g(`properties`))){let e=this.properties,t=[...f(e),...p(e)];for(let n of t)this.createProperty(n,e[n])}let e=this[Symbol.metadata];if(e!==null){let t=litPropertyMetadata.get(e);if(t!==void 0)for(let[e,n]of t)this.elementProperties.set(e,n)}this._$Eh=new Map;for(let[e,t]of this.elementProperties){let n=this._$Eu(e,t);n!==void 0&&this._$Eh.set(n,e)}this.elementStyles=this.finalizeStyles(this.styles)}static finalizeStyles(e){let t=[];if(Array.isArray(e)){let n=new Set(e.flat(1/0).reverse());for(let e of n)t.unshift(c(e))}else e!==void 0&&t.push(c(e));return t}static _$Eu(e,t){let n=t.attribute;return!1===n?void 0:typeof n==`string`?n:typeof e==`string`?e.toLowerCase():void 0}constructor(){super(),this._$Ep=void 0,this.isUpdatePending=!1,this.hasUpdated=!1,this._$Em=null,this._$Ev()}_$Ev(){this._$ES=new Promise(e=>this.enableUpdating=e),this._$AL=new Map,this._$E_(),this.requestUpdate(),this.constructor.l?.forEach(e=>e(this))}addController(e){(this._$EO??=new Set).add(e),this.renderRoot!==void 0&&this.isConnected&&e.hostConnected?.()}removeController(e){this._$EO?.delete(e)}_$E_(){let e=new Map,t=this.constructor.elementProperties;for(let n of t.keys())this.hasOwnProperty(n)&&(e.set(n,this[n]),delete this[n]);e.size>0&&(this._$Ep=e)}createRenderRoot(){let e=this.shadowRoot??this.attachShadow(this.constructor.shadowRootOptions);return s(e,this.constructor.elementStyles),e}connectedCallback(){this.renderRoot??=this.createRenderRoot(),this.enableUpdating(!0),this._$EO?.forEach(e=>e.hostConnected?.())}enableUpdating(e){}disconnectedCallback(){this._$EO?.forEach(e=>e.hostDisconnected?.())}attributeChangedCallback(e,t,n){this._$AK(e,n)}_$ET(e,t){let n=this.constructor.elementProperties.get(e),r=this.constructor._$Eu(e,n);if(r!==void 0&&!0===n.reflect){let i=(n.converter?.toAttribute===void 0?_:n.converter).toAttribute(t,n.type);this._$Em=e,i==null?this.removeAttribute(r):this.setAttribute(r,i),this._$Em=null}}_$AK(e,t){let n=this.constructor,r=n._$Eh.get(e);if(r!==void 0&&this._$Em!==r){let e=n.getPropertyOptions(r),i=typeof e.converter==`function`?{fromAttribute:e.converter}:e.converter?.fromAttribute===void 0?_:e.converter;this._$Em=r;let a=i.fromAttribute(t,e.type);this[r]=a??this._$Ej?.get(r)??a,this._$Em=null}}requestUpdate(e,t,n,r=!1,i){if(e!==void 0){let a=this.constructor;if(!1===r&&(i=this[e]),n??=a.getPropertyOptions(e),!((n.hasChanged??re)(i,t)||n.useDefault&&n.reflect&&i===this._$Ej?.get(e)&&!this.hasAttribute(a._$Eu(e,n))))return;this.C(e,t,n)}!1===this.isUpdatePending&&(this._$ES=this._$EP())}C(e,t,{useDefault:n,reflect:r,wrapped:i},a){n&&!(this._$Ej??=new Map).has(e)&&(this._$Ej.set(e,a??t??this[e]),!0!==i||a!==void 0)||(this._$AL.has(e)||(this.hasUpdated||n||(t=void 0),this._$AL.set(e,t)),!0===r&&this._$Em!==e&&(this._$Eq??=new Set).add(e))}async _$EP(){this.isUpdatePending=!0;try{await this._$ES}catch(e){Promise.reject(e)}let e=this.scheduleUpdate();return e!=null&&await e,!this.isUpdatePending}scheduleUpdate(){return this.performUpdate()}performUpdate(){if(!this.isUpdatePending)return;if(!this.hasUpdated){if(this.renderRoot??=this.createRenderRoot(),this._$Ep){for(let[e,t]of this._$Ep)this[e]=t;this._$Ep=void 0}let e=this.constructor.elementProperties;if(e.size>0)for(let[t,n]of e){let{wrapped:e}=n,r=this[t];!0!==e||this._$AL.has(t)||r===void 0||this.C(t,void 0,n,r)}}let e=!1,t=this._$AL;try{e=this.shouldUpdate(t),e?(this.willUpdate(t),this._$EO?.forEach(e=>e.hostUpdate?.()),this.update(t)):this._$EM()}catch(t){throw e=!1,this._$EM(),t}e&&this._$AE(t)}willUpdate(e){}_$AE(e){this._$EO?.forEach(e=>e.hostUpdated?.()),this.hasUpdated||(this.hasUpdated=!0,this.firstUpdated(e)),this.updated(e)}_$EM(){this._$AL=new Map,this.isUpdatePending=!1}get updateComplete(){return this.getUpdateComplete()}getUpdateComplete(){return this._$ES}shouldUpdate(e){return!0}update(e){this._$Eq&&=this._$Eq.forEach(e=>this._$ET(e,this[e])),this._$EM()}updated(e){}firstUpdated(e){}};v.elementStyles=[],v.shadowRootOptions={mode:`open`},v[g(`elementProperties`)]=new Map,v[g(`finalized`)]=new Map,ne?.({ReactiveElement:v}),(m.reactiveElementVersions??=[]).push(`2.1.2`);var ae=globalThis,oe=e=>e,y=ae.trustedTypes,se=y?y.createPolicy(`lit-html`,{createHTML:e=>e}):void 0,ce=`$lit$`,b=`lit$${Math.random().toFixed(9).slice(2)}$`,le=`?`+b,ue=`<${le}>`,x=document,S=()=>x.createComment(``),C=e=>e===null||typeof e!=`object`&&typeof e!=`function`,de=Array.isArray,fe=e=>de(e)||typeof e?.[Symbol.iterator]==`function`,pe=`[ 	
\f\r]`,w=/<(?:(!--|\/[^a-zA-Z])|(\/?[a-zA-Z][^>\s]*)|(\/?$))/g,me=/-->/g,he=/>/g,T=RegExp(`>|${pe}(?:([^\\s"'>=/]+)(${pe}*=${pe}*(?:[^ \t\n\f\r"'\`<>=]|("|')|))|$)`,`g`),ge=/'/g,_e=/"/g,ve=/^(?:script|style|textarea|title)$/i,E=(e=>(t,...n)=>({_$litType$:e,strings:t,values:n}))(1),D=Symbol.for(`lit-noChange`),O=Symbol.for(`lit-nothing`),ye=new WeakMap,k=x.createTreeWalker(x,129);function be(e,t){if(!de(e)||!e.hasOwnProperty(`raw`))throw Error(`invalid template strings array`);return se===void 0?t:se.createHTML(t)}var xe=(e,t)=>{let n=e.length-1,r=[],i,a=t===2?`<svg>`:t===3?`<math>`:``,o=w;for(let t=0;t<n;t++){let n=e[t],s,c,l=-1,u=0;for(;u<n.length&&(o.lastIndex=u,c=o.exec(n),c!==null);)u=o.lastIndex,o===w?c[1]===`!--`?o=me:c[1]===void 0?c[2]===void 0?c[3]!==void 0&&(o=T):(ve.test(c[2])&&(i=RegExp(`</`+c[2],`g`)),o=T):o=he:o===T?c[0]===`>`?(o=i??w,l=-1):c[1]===void 0?l=-2:(l=o.lastIndex-c[2].length,s=c[1],o=c[3]===void 0?T:c[3]===`"`?_e:ge):o===_e||o===ge?o=T:o===me||o===he?o=w:(o=T,i=void 0);let d=o===T&&e[t+1].startsWith(`/>`)?` `:``;a+=o===w?n+ue:l>=0?(r.push(s),n.slice(0,l)+ce+n.slice(l)+b+d):n+b+(l===-2?t:d)}return[be(e,a+(e[n]||`<?>`)+(t===2?`</svg>`:t===3?`</math>`:``)),r]},Se=class e{constructor({strings:t,_$litType$:n},r){let i;this.parts=[];let a=0,o=0,s=t.length-1,c=this.parts,[l,u]=xe(t,n);if(this.el=e.createElement(l,r),k.currentNode=this.el.content,n===2||n===3){let e=this.el.content.firstChild;e.replaceWith(...e.childNodes)}for(;(i=k.nextNode())!==null&&c.length<s;){if(i.nodeType===1){if(i.hasAttributes())for(let e of i.getAttributeNames())if(e.endsWith(ce)){let t=u[o++],n=i.getAttribute(e).split(b),r=/([.?@])?(.*)/.exec(t);c.push({type:1,index:a,name:r[2],strings:n,ctor:r[1]===`.`?Te:r[1]===`?`?Ee:r[1]===`@`?De:j}),i.removeAttribute(e)}else e.startsWith(b)&&(c.push({type:6,index:a}),i.removeAttribute(e));if(ve.test(i.tagName)){let e=i.textContent.split(b),t=e.length-1;if(t>0){i.textContent=y?y.emptyScript:``;for(let n=0;n<t;n++)i.append(e[n],S()),k.nextNode(),c.push({type:2,index:++a});i.append(e[t],S())}}}else if(i.nodeType===8){if(i.data===le)c.push({type:2,index:a});else{let e=-1;for(;(e=i.data.indexOf(b,e+1))!==-1;)c.push({type:7,index:a}),e+=b.length-1}}a++}}static createElement(e,t){let n=x.createElement(`template`);return n.innerHTML=e,n}};function A(e,t,n=e,r){if(t===D)return t;let i=r===void 0?n._$Cl:n._$Co?.[r],a=C(t)?void 0:t._$litDirective$;return i?.constructor!==a&&(i?._$AO?.(!1),a===void 0?i=void 0:(i=new a(e),i._$AT(e,n,r)),r===void 0?n._$Cl=i:(n._$Co??=[])[r]=i),i!==void 0&&(t=A(e,i._$AS(e,t.values),i,r)),t}var Ce=class{constructor(e,t){this._$AV=[],this._$AN=void 0,this._$AD=e,this._$AM=t}get parentNode(){return this._$AM.parentNode}get _$AU(){return this._$AM._$AU}u(e){let{el:{content:t},parts:n}=this._$AD,r=(e?.creationScope??x).importNode(t,!0);k.currentNode=r;let i=k.nextNode(),a=0,o=0,s=n[0];for(;s!==void 0;){if(a===s.index){let t;s.type===2?t=new we(i,i.nextSibling,this,e):s.type===1?t=new s.ctor(i,s.name,s.strings,this,e):s.type===6&&(t=new Oe(i,this,e)),this._$AV.push(t),s=n[++o]}a!==s?.index&&(i=k.nextNode(),a++)}return k.currentNode=x,r}p(e){let t=0;for(let n of this._$AV)n!==void 0&&(n.strings===void 0?n._$AI(e[t]):(n._$AI(e,n,t),t+=n.strings.length-2)),t++}},we=class e{get _$AU(){return this._$AM?._$AU??this._$Cv}constructor(e,t,n,r){this.type=2,this._$AH=O,this._$AN=void 0,this._$AA=e,this._$AB=t,this._$AM=n,this.options=r,this._$Cv=r?.isConnected??!0}get parentNode(){let e=this._$AA.parentNode,t=this._$AM;return t!==void 0&&e?.nodeType===11&&(e=t.parentNode),e}get startNode(){return this._$AA}get endNode(){return this._$AB}_$AI(e,t=this){e=A(this,e,t),C(e)?e===O||e==null||e===``?(this._$AH!==O&&this._$AR(),this._$AH=O):e!==this._$AH&&e!==D&&this._(e):e._$litType$===void 0?e.nodeType===void 0?fe(e)?this.k(e):this._(e):this.T(e):this.$(e)}O(e){return this._$AA.parentNode.insertBefore(e,this._$AB)}T(e){this._$AH!==e&&(this._$AR(),this._$AH=this.O(e))}_(e){this._$AH!==O&&C(this._$AH)?this._$AA.nextSibling.data=e:this.T(x.createTextNode(e)),this._$AH=e}$(e){let{values:t,_$litType$:n}=e,r=typeof n==`number`?this._$AC(e):(n.el===void 0&&(n.el=Se.createElement(be(n.h,n.h[0]),this.options)),n);if(this._$AH?._$AD===r)this._$AH.p(t);else{let e=new Ce(r,this),n=e.u(this.options);e.p(t),this.T(n),this._$AH=e}}_$AC(e){let t=ye.get(e.strings);return t===void 0&&ye.set(e.strings,t=new Se(e)),t}k(t){de(this._$AH)||(this._$AH=[],this._$AR());let n=this._$AH,r,i=0;for(let a of t)i===n.length?n.push(r=new e(this.O(S()),this.O(S()),this,this.options)):r=n[i],r._$AI(a),i++;i<n.length&&(this._$AR(r&&r._$AB.nextSibling,i),n.length=i)}_$AR(e=this._$AA.nextSibling,t){for(this._$AP?.(!1,!0,t);e!==this._$AB;){let t=oe(e).nextSibling;oe(e).remove(),e=t}}setConnected(e){this._$AM===void 0&&(this._$Cv=e,this._$AP?.(e))}},j=class{get tagName(){return this.element.tagName}get _$AU(){return this._$AM._$AU}constructor(e,t,n,r,i){this.type=1,this._$AH=O,this._$AN=void 0,this.element=e,this.name=t,this._$AM=r,this.options=i,n.length>2||n[0]!==``||n[1]!==``?(this._$AH=Array(n.length-1).fill(new String),this.strings=n):this._$AH=O}_$AI(e,t=this,n,r){let i=this.strings,a=!1;if(i===void 0)e=A(this,e,t,0),a=!C(e)||e!==this._$AH&&e!==D,a&&(this._$AH=e);else{let r=e,o,s;for(e=i[0],o=0;o<i.length-1;o++)s=A(this,r[n+o],t,o),s===D&&(s=this._$AH[o]),a||=!C(s)||s!==this._$AH[o],s===O?e=O:e!==O&&(e+=(s??``)+i[o+1]),this._$AH[o]=s}a&&!r&&this.j(e)}j(e){e===O?this.element.removeAttribute(this.name):this.element.setAttribute(this.name,e??``)}},Te=class extends j{constructor(){super(...arguments),this.type=3}j(e){this.element[this.name]=e===O?void 0:e}},Ee=class extends j{constructor(){super(...arguments),this.type=4}j(e){this.element.toggleAttribute(this.name,!!e&&e!==O)}},De=class extends j{constructor(e,t,n,r,i){super(e,t,n,r,i),this.type=5}_$AI(e,t=this){if((e=A(this,e,t,0)??O)===D)return;let n=this._$AH,r=e===O&&n!==O||e.capture!==n.capture||e.once!==n.once||e.passive!==n.passive,i=e!==O&&(n===O||r);r&&this.element.removeEventListener(this.name,this,n),i&&this.element.addEventListener(this.name,this,e),this._$AH=e}handleEvent(e){typeof this._$AH==`function`?this._$AH.call(this.options?.host??this.element,e):this._$AH.handleEvent(e)}},Oe=class{constructor(e,t,n){this.element=e,this.type=6,this._$AN=void 0,this._$AM=t,this.options=n}get _$AU(){return this._$AM._$AU}_$AI(e){A(this,e)}};(0,ae.litHtmlPolyfillSupport)?.(Se,we),(ae.litHtmlVersions??=[]).push(`3.3.3`);var ke=(e,t,n)=>{let r=n?.renderBefore??t,i=r._$litPart$;if(i===void 0){let e=n?.renderBefore??null;r._$litPart$=i=new we(t.insertBefore(S(),e),e,void 0,n??{})}return i._$AI(e),i},Ae=globalThis,M=class extends v{constructor(){super(...arguments),this.renderOptions={host:this},this._$Do=void 0}createRenderRoot(){let e=super.createRenderRoot();return this.renderOptions.renderBefore??=e.firstChild,e}update(e){let t=this.render();this.hasUpdated||(this.renderOptions.isConnected=this.isConnected),super.update(e),this._$Do=ke(t,this.renderRoot,this.renderOptions)}connectedCallback(){super.connectedCallback(),this._$Do?.setConnected(!0)}disconnectedCallback(){super.disconnectedCallback(),this._$Do?.setConnected(!1)}render(){return D}};M._$litElement$=!0,M.finalized=!0,Ae.litElementHydrateSupport?.({LitElement:M}),(0,Ae.litElementPolyfillSupport)?.({LitElement:M}),(Ae.litElementVersions??=[]).push(`4.2.2`);var je={attribute:!0,type:String,converter:_,reflect:!1,hasChanged:re},Me=(e=je,t,n)=>{let{kind:r,metadata:i}=n,a=globalThis.litPropertyMetadata.get(i);if(a===void 0&&globalThis.litPropertyMetadata.set(i,a=new Map),r===`setter`&&((e=Object.create(e)).wrapped=!0),a.set(n.name,e),r===`accessor`){let{name:r}=n;return{set(n){let i=t.get.call(this);t.set.call(this,n),this.requestUpdate(r,i,e,!0,n)},init(t){return t!==void 0&&this.C(r,void 0,e,t),t}}}if(r===`setter`){let{name:r}=n;return function(n){let i=this[r];t.call(this,n),this.requestUpdate(r,i,e,!0,n)}}throw Error(`Unsupported decorator location: `+r)};function N(e){return(t,n)=>typeof n==`object`?Me(e,t,n):((e,t,n)=>{let r=t.hasOwnProperty(n);return t.constructor.createProperty(n,e),r?Object.getOwnPropertyDescriptor(t,n):void 0})(e,t,n)}function P(e){return N({...e,state:!0,attribute:!1})}var Ne=(e,t,n)=>(n.configurable=!0,n.enumerable=!0,Reflect.decorate&&typeof t!=`object`&&Object.defineProperty(e,t,n),n);function Pe(e,t){return(n,r,i)=>{let a=t=>t.renderRoot?.querySelector(e)??null;if(t){let{get:e,set:t}=typeof r==`object`?n:i??(()=>{let e=Symbol();return{get(){return this[e]},set(t){this[e]=t}}})();return Ne(n,r,{get(){let n=e.call(this);return n===void 0&&(n=a(this),(n!==null||this.hasUpdated)&&t.call(this,n)),n}})}return Ne(n,r,{get(){return a(this)}})}}function Fe(e){let t=Number.parseInt(e.slice(1),16);return[(t>>16&255)/255,(t>>8&255)/255,(t&255)/255]}var Ie={diverging:[`#2166ac`,`#4393c3`,`#92c5de`,`#d1e5f0`,`#f7f7f7`,`#fddbc7`,`#f4a582`,`#d6604d`,`#b2182b`].map(Fe),sequential:[`#440154`,`#472d7b`,`#3b528b`,`#2c728e`,`#21918c`,`#28ae80`,`#5ec962`,`#addc30`,`#fde725`].map(Fe),colorblind:[`#542788`,`#8073ac`,`#b2abd2`,`#d8daeb`,`#f7f7f7`,`#fee0b6`,`#fdb863`,`#e08214`,`#b35806`].map(Fe)};function F(e){return e!==`sequential`}function I(e,t){let n=Math.min(1,Math.max(0,t))*(e.length-1),r=Math.min(e.length-2,Math.floor(n)),i=n-r,a=e[r]??[0,0,0],o=e[r+1]??a;return[a[0]+(o[0]-a[0])*i,a[1]+(o[1]-a[1])*i,a[2]+(o[2]-a[2])*i]}function Le(e,t){let n;return n=F(e.scale)?t<=e.comfort?.5*((t-e.min)/(e.comfort-e.min)):.5+.5*((t-e.comfort)/(e.max-e.comfort)):(t-e.min)/(e.max-e.min),n=Math.min(1,Math.max(0,n)),e.discrete&&(n=(Math.min(e.steps-1,Math.floor(n*e.steps))+.5)/e.steps),n}function Re(e,t){return I(Ie[e.scale],Le(e,t))}function ze(e,t){return F(e.scale)?t<=.5?e.min+(e.comfort-e.min)*(t/.5):e.comfort+(e.max-e.comfort)*((t-.5)/.5):e.min+(e.max-e.min)*t}function Be(e,t){return e===`humidity`?{min:20,max:80,comfort:50}:t===`°F`?{min:61,max:79,comfort:70}:{min:16,max:26,comfort:21}}function Ve(e,t){return e===`humidity`?65:t===`°F`?75:24}function L(e){let t=e=>Math.round(Math.min(1,Math.max(0,e))*255);return`rgb(${t(e[0])}, ${t(e[1])}, ${t(e[2])})`}var He=[1,2,2.5,5],Ue=7;function We(e){let t=e.max-e.min;if(!(t>0)||!Number.isFinite(t))return[e.min];let n=F(e.scale)&&Number.isInteger(e.comfort*2)?e.comfort:0,r=Math.floor(Math.log10(t/Ue))-1;for(;;){for(let t of He){let i=t*10**r,a=Math.ceil((e.min-n)/i-1e-9),o=Math.floor((e.max-n)/i+1e-9);if(o-a+1<=Ue)return Array.from({length:o-a+1},(e,t)=>Number((n+(a+t)*i).toFixed(9)))}r+=1}}function Ge(e,t){let n=Ie[e.scale],r=[];if(e.discrete)for(let t=0;t<e.steps;t+=1){let i=L(I(n,(t+.5)/e.steps)),a=(t/e.steps*100).toFixed(2),o=((t+1)/e.steps*100).toFixed(2);r.push(`${i} ${a}%`,`${i} ${o}%`)}else for(let e=0;e<=16;e+=1)r.push(`${L(I(n,e/16))} ${(e/16*100).toFixed(2)}%`);let i=e.discrete?Array.from({length:e.steps+1},(t,n)=>{let r=n/e.steps;return{value:ze(e,r),position:r}}):We(e).map(t=>({value:t,position:Le(e,t)})),a=null,o=null;for(let n of t)n!==null&&(n<e.min&&(a===null||n<a)&&(a=n),n>e.max&&(o===null||n>o)&&(o=n));return{gradient:`to right, ${r.join(`, `)}`,ticks:i,below:a,above:o}}function Ke(e,t){return e===`humidity`?{tick:5,minHalfWidth:10}:t===`°F`?{tick:2,minHalfWidth:4}:{tick:1,minHalfWidth:2}}var qe=.5;function Je(e,t,n){let r=e/t,i=n?Math.ceil(r-1e-9):Math.floor(r+1e-9);return Number((i*t).toFixed(9))}function Ye(e,t,n,r,i){let a=r?1:-1,o=Je(e+a*Math.max(a*(t-e),n.minHalfWidth),n.tick,r);if(i===void 0||a*(o-i)>=0)return o;let s=Je(t+a*qe*n.tick,n.tick,r),c=r?Math.max(o,s):Math.min(o,s);return a*(c-i)<0?c:i}function Xe(e,t,n,r,i){let a=Be(t,n),o=a.max-a.min,s=r.min===void 0?r.max===void 0?`auto`:`fixed_max`:r.max===void 0?`fixed_min`:`fixed`,c=r.comfort??a.comfort,l=1/0,u=-1/0;for(let t of e)t!==null&&Number.isFinite(t)&&(l=Math.min(l,t),u=Math.max(u,t));let d=i?.kind===s?i:void 0,f,p;if(l>u)f=r.min??d?.min??c-(a.comfort-a.min),p=r.max??d?.max??c+(a.max-a.comfort);else{let e=Ke(t,n);if(s===`auto`){let e=Math.max(c-l,u-c,0);l=c-e,u=c+e}f=r.min??Ye(c,l,e,!1,d?.min),p=r.max??Ye(c,u,e,!0,d?.max)}return f<p||(r.min===void 0?f=p-o:p=f+o),c>f&&c<p||(c=(f+p)/2),{min:f,max:p,comfort:c,kind:s}}function Ze(e,t){return{scale:e.scale,min:t.min,max:t.max,comfort:t.comfort,steps:e.steps,discrete:e.discrete}}var Qe=`roomcanvas-card`,$e=`RoomCanvas`,et=`https://github.com/roomcanvas/roomcanvas#readme`,tt=[`rooms`,`surfaces`,`volume`,`slice`,`plain`],nt=[`temperature`,`humidity`],rt=[`diverging`,`sequential`,`colorblind`],it=[`hidden`,`faded`,`shown`],at={config:{error:`RoomCanvas card: {message}`,not_mapping:`the configuration must be a mapping of keys to values.`,unknown_key:`unknown key {keys}; allowed keys are {allowed}.`,unknown_keys:`unknown keys {keys}; allowed keys are {allowed}.`,type_required:`'type' is required (use '{type}').`,non_empty_string:`'{key}' must be a non-empty string.`,one_of:`'{key}' must be one of {allowed} (got {value}).`,number:`'{key}' must be a number (got {value}).`,whole_number:`'{key}' must be a whole number (got {value}).`,between:`'{key}' must be between {min} and {max} (got {value}).`,boolean:`'{key}' must be true or false (got {value}).`,speed:`'{key}' must be a number of steps per second between {min} and {max} (got {value}).`,min_below_max:`'min' ({min}) must be below 'max' ({max}).`,comfort_between:`'comfort' ({comfort}) must lie between 'min' and 'max'.`,views:{not_list:`'views' must be a list of views, each with 'name', 'position' and 'target' (got {value}).`,too_many:`'views' may hold at most {max} views (got {count}).`,not_mapping:`'{where}' must be a mapping with 'name', 'position' and 'target' (got {value}).`,unknown_key:`'{where}' has unknown key {keys}; allowed keys are {allowed}.`,unknown_keys:`'{where}' has unknown keys {keys}; allowed keys are {allowed}.`,repeated_name:`'{where}.name' repeats the view name '{name}'.`,point:`'{where}' must be a list of three numbers [x, y, z] in metres (got {value}).`,same_point:`'{where}': 'position' and 'target' must not be the same point.`},view:{not_name:`'view' must be the name of one of 'views' (got {value}).`,no_views:`'view' must be the name of one of 'views', but there are no views (got {value}).`,unknown:`'view' must be the name of one of 'views' ({names}) (got {value}).`}},option:{title:`Title`,entry:`RoomCanvas home`,mode:`Colouring`,quantity:`Quantity`,scale:`Colour scale`,discrete:`Discrete steps`,min:`Scale minimum (empty: automatic)`,max:`Scale maximum (empty: automatic)`,comfort:`Comfort value (white)`,steps:`Steps`,wall_height:`Wall height`,ceiling:`Ceilings`,labels:`Room labels`,sensors:`Sensor markers`,transfer:`Volume opacity`,opacity:`Volume density (opacity of 1 m of air)`,slice_height:`Slice height`,time_bar:`Time bar (history and playback)`,history_range:`History range`,speed:`Playback speed (steps per second)`,threshold:`Threshold (threshold view and volume threshold; empty for off)`,threshold_direction:`Threshold view: time above or below`},choice:{mode:{rooms:`Room means`,surfaces:`Surfaces (interpolated)`,volume:`Volume (the rooms' air)`,slice:`Slice (a horizontal plane)`,plain:`None (the model only)`},quantity:{temperature:`Temperature`,humidity:`Humidity`},scale:{diverging:`Diverging (blue, white, red)`,sequential:`Sequential (viridis)`,colorblind:`Colour-blind safe (purple, white, orange)`},ceiling:{hidden:`Hidden`,faded:`Faded`,shown:`Shown`},transfer:{extremes:`Highlight extremes`,fog:`Uniform fog`,threshold:`Only above the threshold`},history_range:{"24h":`Last 24 hours`,"7d":`Last 7 days`,"30d":`Last 30 days`,"365d":`Last year`},threshold_direction:{above:`Above`,below:`Below`}},editor:{unknown_home:`{entry} (no such home is set up)`},card:{picker:{description:`Your home in 3D, coloured by its temperature or humidity.`},status:{no_webgl2:`This browser cannot show the 3D view: WebGL2 is not available. Turn on hardware acceleration, or open the dashboard in a current browser.`,failed:`The 3D view could not start: {message}`,choose_home:{title:`There are {count} RoomCanvas homes. Which one should this card show?`,how:`Choose it under “RoomCanvas home” in the card's editor (Edit card), or set 'entry' in the card's YAML to its id.`},context_lost:`The graphics context was lost; waiting for the browser to restore it…`,starting:`Loading the 3D view…`,loading:`Loading the home… {percent} %`,fallback:{surfaces:`Colouring the surfaces needs the home's distance volumes, which its bundle does not have yet; showing the room means.`,volume:`The volume view needs the home's distance volumes, which its bundle does not have yet; showing the room means.`,slice:`The slice view needs the home's distance volumes, which its bundle does not have yet; showing the room means.`}},legend:{scale:`{quantity} colour scale`,below:`Below the scale`,above:`Above the scale`,range:{auto:`auto {min}–{max} {unit}`,fixed:`fixed {min}–{max} {unit}`,fixed_min:`fixed {min} – auto {max} {unit}`,fixed_max:`auto {min} – fixed {max} {unit}`},range_auto_title:`The range follows the indoor values around comfort; set min and max to fix it.`,range_set_title:`Set by the card's min and max; an end left unset follows the indoor values.`,share_above:`Share of the time above {value}`,share_below:`Share of the time below {value}`,share_range:`0–100 %`},stage:{reset:`Reset view`,slice:`Slice height`,slice_title:`Height of the slice above the floor`},bubble:{label:`Value at this point`,details:`Details`,close:`Close`},views:{toolbar:`Camera views`,copy_title:`Copy as YAML for the card's views`,copy:`Copy {name} as YAML`,delete_title:`Delete this view`,delete:`Delete {name}`,save:`Save this view`,yaml:`View as YAML`,close:`Close`,saved:`Saved {name}`,copied:`Copied {name} as YAML`,not_kept:`This browser cannot keep views`},time:{modes:`Time`,live:`Live`,history:`History`,range:`Range`,custom:`Custom…`,interval:`Interval`,resolution:{"5minute":`5 minutes`,hour:`Hour`,day:`Day`,week:`Week`,month:`Month`},auto:{"5minute":`Auto (5 minutes)`,hour:`Auto (hour)`,day:`Auto (day)`,week:`Auto (week)`,month:`Auto (month)`},aggregate:`Aggregate`,aggregates:{mean:`Mean`,min:`Minimum`,max:`Maximum`},loading:`Loading the history…`,from:`From`,to:`to`,play:`Play`,pause:`Pause`,shown_time:`Shown time`,speed:`Speed (steps per second)`,loop:`Loop`,threshold_toggle:`Time`,direction:`Above or below`,above:`above`,below:`below`,threshold:`Threshold`,error:{range_order:`The range must end after it starts.`,too_many_points:`This range has too many points at this interval: choose a longer interval or a shorter range.`,no_recorder:`History needs Home Assistant's recorder, which is not loaded.`,no_history:`This version of the RoomCanvas integration has no history: update it.`,refused:`The history request was refused ({message}).`,refused_invalid:`invalid`,not_found:`The history could not be loaded: the RoomCanvas home was not found.`,failed_because:`The history could not be loaded ({message}).`,failed:`The history could not be loaded.`}}},home_error:{ambiguous_entry:`there are several RoomCanvas homes; set 'entry' in the card's configuration to the one to show.`,no_home:`no RoomCanvas home is set up yet: add the RoomCanvas integration first.`,no_entry:`there is no RoomCanvas home with entry id '{entry}'.`,not_loaded:`the RoomCanvas integration is not loaded (or too old for this card); restart Home Assistant after installing it.`,failed_because:`the home could not be loaded ({message}).`,failed:`the home could not be loaded.`}},ot={de:()=>import(`./de-YzO7ZKwc.js`)},st=[`en`,...Object.keys(ot)],R=new Map([[`en`,at]]),ct=new Map;function lt(){return typeof document>`u`?``:document.documentElement.lang}function z(e){let t=(e===void 0?lt():typeof e==`string`?e:e.locale?.language??e.language??``).toLowerCase();return[t,t.split(`-`)[0]??t].find(e=>st.includes(e))??`en`}function ut(e,t){let n=e;for(let e of t.split(`.`)){if(n===void 0||typeof n==`string`)return;n=n[e]}return typeof n==`string`?n:void 0}function dt(e,t){return t===void 0?e:e.replace(/\{(\w+)\}/g,(e,n)=>{let r=t[n];return r===void 0?e:String(r)})}function ft(e,t,n){return dt(ut(e,t)??ut(at,t)??t,n)}function B(e,t,n){return ft(R.get(z(e)),t,n)}function pt(e){return(t,n)=>B(e,t,n)}function mt(e){return R.has(z(e))}function V(e){let t=z(e),n=ot[t];if(n===void 0||R.has(t))return Promise.resolve();let r=ct.get(t);return r===void 0&&(r=n().then(e=>{R.set(t,e.default)},()=>{ct.delete(t)}),ct.set(t,r)),r}V(void 0);function ht(e){let t=e?.homes;if(!Array.isArray(t))throw Error(`the integration sent no list of homes.`);return t.flatMap(e=>{let{entry_id:t,title:n}=e??{};return typeof t!=`string`||t===``?[]:[{entry_id:t,title:typeof n==`string`&&n!==``?n:t}]})}var gt=class extends Error{constructor(e,t){super(t),this.homes=e,this.name=`HomeChoiceError`}},_t=`roomcanvas-bundle`;function vt(e){let t=e;if(typeof t!=`object`||!t||typeof t.bundle!=`object`)throw Error(`the integration sent no home bundle.`);let n=t.bundle;if(n.format!==`roomcanvas-bundle`||n.version!==1)throw Error(`the home bundle has format ${JSON.stringify(n.format)} version ${JSON.stringify(n.version)}; this card reads ${_t} version 1. Update the card or rebuild the bundle.`);for(let e of[`model.glb`,`structure.gltf`])if(typeof t.files?.[e]!=`string`)throw Error(`the home has no ${e}.`);return t}function yt(e,t,n){let r=e?.code,i=e?.message,a=pt(n);return r===`ambiguous_entry`?a(`home_error.ambiguous_entry`):r===`not_found`&&t!==void 0?a(`home_error.no_entry`,{entry:t}):r===`no_entry`?t===void 0?a(`home_error.no_home`):a(`home_error.no_entry`,{entry:t}):r===`unknown_command`?a(`home_error.not_loaded`):typeof i==`string`&&i!==``?a(`home_error.failed_because`,{message:i}):e instanceof Error?a(`home_error.failed_because`,{message:e.message}):a(`home_error.failed`)}function bt(e,t){return e===`humidity`?`%`:t.config.unit_system.temperature===`°F`?`°F`:`°C`}function H(e,t,n,r){let i=Math.abs(e)<.5*10**-r?0:e;return new Intl.NumberFormat(t,{minimumFractionDigits:n,maximumFractionDigits:r}).format(i)}function U(e,t,n=`en`){if(e===null)return`–`;let r=t===`%`?0:1,i=H(e,n,r,r);return t===`%`?`${i} %`:`${i} ${t}`}function xt(e){let t=e;return typeof t==`object`&&!!t&&t.format===`roomcanvas-distance-atlas`&&t.version===1&&t.encoding===`x-delta-u16`&&t.grid?.axis_order===`zyx`&&t.tiles?.slice_axis===`z`}function St(e){return(t,n)=>{throw Error(B(e,`config.error`,{message:B(e,t,n)}))}}var W=e=>e.map(e=>`'${e}'`).join(`, `);function Ct(e){return typeof e==`object`&&!!e&&!Array.isArray(e)}var wt=[`extremes`,`fog`,`threshold`],Tt=`extremes`,Et=.8,Dt=[.02,.95],Ot=1.1,kt=[.05,3],At={extremes:0,fog:1,threshold:2},jt=.2,Mt=.5;function Nt(e){return-Math.log1p(-Math.min(.999,Math.max(0,e)))+0}function Pt(e,t){return(e+t)/2}function Ft(e){let t=Nt(e.opacity)*(e.transfer===`fog`?Mt:1);return[At[e.transfer],e.threshold,t,jt]}var It=[.5,1,2,4,8,16],Lt=[.1,60],Rt=[`above`,`below`],zt=[`24h`,`7d`,`30d`,`365d`],Bt={"24h":86400,"7d":604800,"30d":2592e3,"365d":31536e3},Vt=[`5minute`,`hour`,`day`,`week`,`month`],Ht=[`mean`,`min`,`max`],Ut={"5minute":300,hour:3600,day:86400,week:604800,month:2630016};function Wt(e){let t=e.end-e.start;return t<=3024e3?`hour`:t<=3456e4?`day`:t<=158112e3?`week`:`month`}function Gt(e,t){let n=Math.ceil(t/3600)*3600;return{start:n-Bt[e],end:n}}function Kt(e,t){let n=0,r=e.start.length-1;for(;n<=r;){let i=n+r>>1;if(t<(e.start[i]??0))r=i-1;else if(t>=(e.end[i]??0))n=i+1;else return i}return-1}function G(e,t){if(e===void 0)return null;let n=Kt(e,t);if(n<0)return null;let r=e.start[n]??0,i=e.end[n]??0,a=e.value[n]??0,o=(r+i)/2,s=t<o?n-1:n+1,c=t<o?e.end[s]===r:e.start[s]===i;if(s<0||s>=e.start.length||!c)return a;let l=((e.start[s]??0)+(e.end[s]??0))/2,u=e.value[s]??a,d=(t-o)/(l-o);return a+(u-a)*d}function qt(e){let t=new Set;for(let n of Object.values(e))if(n!==void 0)for(let e of n.start)t.add(e);return[...t].sort((e,t)=>e-t)}function Jt(e){let t=new Map;for(let n of e)for(let[e,r]of Object.entries(n.series)){if(r===void 0)continue;let n=t.get(e)??[];r.start.forEach((e,t)=>n.push([e,r.end[t]??e,r.value[t]??0])),t.set(e,n)}let n={};for(let[e,r]of t){r.sort((e,t)=>e[0]-t[0]);let t=r.filter((e,t)=>t===0||e[0]!==r[t-1]?.[0]);n[e]={start:t.map(e=>e[0]),end:t.map(e=>e[1]),value:t.map(e=>e[2])}}return n}function Yt(e,t,n,r){let i={},a={};for(let[o,s]of Object.entries(t.rooms)){let t=s?.[n];i[o]=t===void 0?null:G(e[t],r);let c=s?.window;c!==void 0&&(a[o]=G(e[c],r))}let o={};for(let[i,a]of Object.entries(t.sensors)){let t=a?.[n];o[i]=t===void 0?null:G(e[t],r)}let s=t.outdoor[n];return{rooms:i,windows:a,sensors:o,outdoor:s===void 0?null:G(e[s],r)}}function Xt(e,t){let n=t===`hour`?604800:t===`5minute`?86400:1/0;if(!Number.isFinite(n))return[{...e}];let r=[];for(let t=Math.floor(e.start/n)*n;t<e.end;t+=n)r.push({start:Math.max(e.start,t),end:Math.min(e.end,t+n)});return r}function Zt(e,t){let n=e.findIndex(e=>t>=e.start&&t<e.end);return n>=0?n:t<(e[0]?.start??0)?0:e.length-1}var K={title:{kind:`text`},entry:{kind:`entry`,integration:`roomcanvas`},mode:{kind:`choice`,values:tt,default:`rooms`},quantity:{kind:`choice`,values:nt,default:`temperature`},scale:{kind:`choice`,values:rt,default:`diverging`,group:`scale`},discrete:{kind:`boolean`,default:!1,group:`scale`},min:{kind:`number`,step:.5,group:`scale`},max:{kind:`number`,step:.5,group:`scale`},comfort:{kind:`number`,step:.5,group:`scale`},steps:{kind:`number`,default:9,range:[2,20],integer:!0,step:1,group:`scale`},wall_height:{kind:`number`,default:1.4,range:[.3,6],step:.05,slider:!0,unit:`m`,group:`model`},ceiling:{kind:`choice`,values:it,default:`hidden`,group:`model`},labels:{kind:`boolean`,default:!0,group:`model`},sensors:{kind:`boolean`,default:!0,group:`model`},transfer:{kind:`choice`,values:wt,default:Tt,group:`volume_and_time`},opacity:{kind:`number`,default:Et,range:Dt,step:.01,slider:!0,group:`volume_and_time`},slice_height:{kind:`number`,default:Ot,range:kt,step:.05,slider:!0,unit:`m`,group:`volume_and_time`},time_bar:{kind:`boolean`,default:!0,group:`volume_and_time`},history_range:{kind:`choice`,values:zt,default:`24h`,group:`volume_and_time`},speed:{kind:`number`,default:2,range:Lt,step:.1,error:`config.speed`,group:`volume_and_time`},threshold:{kind:`number`,step:.5,group:`volume_and_time`},threshold_direction:{kind:`choice`,values:Rt,default:`above`,group:`volume_and_time`}},Qt=[`name`,`position`,`target`];function $t(e,t,n){return Array.isArray(e)&&e.length===3&&e.every(e=>typeof e==`number`&&Number.isFinite(e))||n(`config.views.point`,{where:t,value:JSON.stringify(e)}),[e[0],e[1],e[2]]}function en(e,t,n,r){Ct(e)||r(`config.views.not_mapping`,{where:t,value:JSON.stringify(e)});let i=Object.keys(e).filter(e=>!Qt.includes(e));i.length>0&&r(i.length>1?`config.views.unknown_keys`:`config.views.unknown_key`,{where:t,keys:W(i),allowed:W(Qt)});let a=e.name;(typeof a!=`string`||a.trim()===``)&&r(`config.non_empty_string`,{key:`${t}.name`}),n.has(a)&&r(`config.views.repeated_name`,{where:t,name:a}),n.add(a);let o=$t(e.position,`${t}.position`,r),s=$t(e.target,`${t}.target`,r);return Math.hypot(o[0]-s[0],o[1]-s[1],o[2]-s[2])<.01&&r(`config.views.same_point`,{where:t}),{name:a,position:o,target:s}}function tn(e,t){let n=St(t);if(e===void 0)return[];Array.isArray(e)||n(`config.views.not_list`,{value:JSON.stringify(e)}),e.length>20&&n(`config.views.too_many`,{max:20,count:e.length});let r=new Set;return e.map((e,t)=>en(e,`views[${t}]`,r,n))}function nn(e,t,n){let r=St(n);if(e===void 0)return;let i=JSON.stringify(e);return(typeof e!=`string`||e.trim()===``)&&r(`config.view.not_name`,{value:i}),t.some(t=>t.name===e)||(t.length===0&&r(`config.view.no_views`,{value:i}),r(`config.view.unknown`,{names:W(t.map(e=>e.name)),value:i})),e}var rn=`custom:${Qe}`,an=[`type`,...Object.keys(K),`views`,`view`],on=[`grid_options`,`layout_options`,`view_layout`,`visibility`];function sn(e,t,n,r){let i=JSON.stringify(n),a=t.range,o=typeof n==`number`&&Number.isFinite(n),s=o&&(a===void 0||n>=a[0]&&n<=a[1]);return t.error!==void 0&&!s&&r(t.error,{key:e,min:a?.[0]??``,max:a?.[1]??``,value:i}),(!o||t.integer===!0&&!Number.isInteger(n))&&r(t.integer===!0?`config.whole_number`:`config.number`,{key:e,value:i}),!s&&a!==void 0&&r(`config.between`,{key:e,min:a[0],max:a[1],value:i}),n}function cn(e,t,n,r){if(n===void 0)return`default`in t?t.default:void 0;switch(t.kind){case`text`:case`entry`:return(typeof n!=`string`||n.trim()===``)&&r(`config.non_empty_string`,{key:e}),n;case`choice`:return t.values.some(e=>e===n)||r(`config.one_of`,{key:e,allowed:W(t.values),value:JSON.stringify(n)}),n;case`boolean`:return typeof n!=`boolean`&&r(`config.boolean`,{key:e,value:JSON.stringify(n)}),n;case`number`:return sn(e,t,n,r)}}function ln(e,t){let{min:n,max:r,comfort:i}=e;n!==void 0&&r!==void 0&&!(n<r)&&t(`config.min_below_max`,{min:n,max:r}),i!==void 0&&(n!==void 0&&i<=n||r!==void 0&&i>=r)&&t(`config.comfort_between`,{comfort:i})}function un(e,t){let n=St(t);Ct(e)||n(`config.not_mapping`);let r=Object.keys(e).filter(e=>!an.includes(e)&&!on.includes(e));r.length>0&&n(r.length>1?`config.unknown_keys`:`config.unknown_key`,{keys:W(r),allowed:W(an)});let i=e.type;(typeof i!=`string`||i===``)&&n(`config.type_required`,{type:rn});let a=Object.fromEntries(Object.entries(K).map(([t,r])=>[t,cn(t,r,e[t],n)]));ln(a,n);let o=tn(e.views,t),s=nn(e.view,o,t);return{type:i,...a,views:o,view:s}}function dn(){return{type:rn}}function fn(e,t){let n=nt.find(t=>t===e.quantity)??K.quantity.default,r=t=>{let n=e[t];return typeof n==`number`&&Number.isFinite(n)?n:void 0},{comfort:i}=Xe([],n,bt(n,{config:{unit_system:{temperature:t??``}}}),{min:r(`min`),max:r(`max`),comfort:r(`comfort`)});return{comfort:i}}var q=new Map,pn=4;async function mn(e){return ht(await e.callWS({type:`roomcanvas/homes`}))}async function hn(e,t){let n;try{n=await e.callWS(t===void 0?{type:`roomcanvas/home`}:{type:`roomcanvas/home`,entry_id:t})}catch(n){let r=yt(n,t,e);if(n?.code===`ambiguous_entry`){let t=await mn(e).catch(()=>[]);if(t.length>1)throw new gt(t,r)}throw Error(r,{cause:n})}return vt(n)}async function gn(e,t,n,r){let i=q.get(n);if(i!==void 0)return r(i.byteLength),i;let a;try{a=await e.fetchWithAuth(n)}catch(e){throw Error(`${t} could not be fetched (${e instanceof Error?e.message:String(e)}).`,{cause:e})}if(!a.ok)throw Error(`${t} could not be fetched (HTTP ${a.status}).`);let o;if(a.body===null)o=await a.arrayBuffer(),r(o.byteLength);else{let e=a.body.getReader(),t=[],n=0;for(;;){let{done:i,value:a}=await e.read();if(i)break;t.push(a),n+=a.byteLength,r(a.byteLength)}let i=new Uint8Array(n),s=0;for(let e of t)i.set(e,s),s+=e.byteLength;o=i.buffer}return q.size>=pn&&q.clear(),q.set(n,o),o}async function _n(e,t,n,r=[]){let i=[`model.glb`,`structure.gltf`,...r],a=i.reduce((e,n)=>e+(t.bundle.files[n]?.size??0),0),o=0;n(0,a);let s=e=>{o+=e,n(Math.min(o,a),a)},[c,l,...u]=await Promise.all(i.map(n=>{let r=t.files[n];if(r===void 0)throw Error(`the home has no ${n}.`);return gn(e,n,r,s)}));if(c===void 0||l===void 0)throw Error(`the home has no model.`);let d={};return r.forEach((e,t)=>{let n=u[t];n!==void 0&&(d[e]=n)}),{home:t,model:c,structure:l,distanceImages:d}}async function vn(){let{createEditor:e}=await import(`./roomcanvas-card-editor-BSIDxvjp.js`);return e({options:K,localize:B,loadTranslations:V,homes:mn,scaleDefaults:fn})}var yn=class{constructor(e,t){this.host=e,this.source=t,this.t=(e,t)=>B(this.source(),e,t),e.addController(this)}hostUpdate(){let e=z(this.source());e!==this.language&&(this.language=e,mt(e)||V(e).then(()=>{this.language===e&&mt(e)&&this.host.requestUpdate()}))}},bn=12,xn=[`above`,`below`,`right`,`left`];function Sn(e,t,n){let r=bn,i=(e,t,n)=>Math.min(Math.max(e,t),Math.max(t,n-t));if(t===`above`||t===`below`){let a=i(e.x,75,n.width),o=t===`above`?e.y-r-96:e.y+r;return{left:a,top:e.y,box:{left:a-75,right:a+75,top:o,bottom:o+96}}}let a=i(e.y,48,n.height),o=t===`right`?e.x+r:e.x-r-150;return{left:e.x,top:a,box:{left:o,right:o+150,top:a-48,bottom:a+48}}}var Cn=(e,t)=>e.left<t.right&&t.left<e.right&&e.top<t.bottom&&t.top<e.bottom;function wn(e,t,n,r){let i=xn.map((i,a)=>{let{left:o,top:s,box:c}=Sn(e,i,t);return{side:i,left:o,top:s,order:a,fits:c.left>=0&&c.top>=0&&c.right<=t.width&&c.bottom<=t.height,coversOwn:n!==void 0&&Cn(c,n),covered:r.filter(e=>Cn(c,e)).length}}),a=e=>(e.coversOwn?1e3:0)+(e.fits?0:100)+e.covered*10+e.order,o=i.reduce((e,t)=>a(t)<a(e)?t:e);return{side:o.side,left:o.left,top:o.top,hidesChip:o.coversOwn}}function Tn(e,t,n,r,i){let a=e.placement??(()=>{let{left:n,top:r}=Sn(e,`above`,{width:t,height:1/0});return{side:`above`,left:n,top:r,hidesChip:!1}})();return E`<div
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
        ${e.entityId===void 0?null:E`<button type="button" class="point-details" @click=${n}>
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
    </div>`}var En=o`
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
`;function Dn(e,t=window){let n=t.customCards??=[];n.some(t=>t.type===e.type)||n.push(e)}async function On(e,t,n=()=>customElements){let r=()=>{let r=n();r.get(e)||r.define(e,t)};r(),await n().whenDefined(`home-assistant`),r()}var kn=new Map;function An(e){let t=kn.get(e);return t===void 0&&(t=new Intl.DateTimeFormat(`en-US`,{timeZone:e,hourCycle:`h23`,year:`numeric`,month:`2-digit`,day:`2-digit`,hour:`2-digit`,minute:`2-digit`,second:`2-digit`}),kn.set(e,t)),t}function jn(e,t){let n={};for(let r of An(t).formatToParts(new Date(e)))r.type!==`literal`&&(n[r.type]=Number(r.value));return n}function Mn(e,t){let n=jn(e,t);return Date.UTC(n.year??1970,(n.month??1)-1,n.day??1,n.hour??0,n.minute??0,n.second??0)-Math.floor(e/1e3)*1e3}function Nn(e,t){let n=jn(e*1e3,t),r=(e,t=2)=>String(e??0).padStart(t,`0`);return`${r(n.year,4)}-${r(n.month)}-${r(n.day)}T${r(n.hour)}:${r(n.minute)}`}function Pn(e,t){let n=/^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2})(?::(\d{2}))?$/.exec(e);if(n===null)return null;let[,r,i,a,o,s,c]=n,l=Date.UTC(Number(r),Number(i)-1,Number(a),Number(o),Number(s),Number(c??0));if(!Number.isFinite(l))return null;let u=[Mn(l-864e5,t),Mn(l,t)];u.sort((e,t)=>t-e);for(let e of u){let n=l-e;if(Mn(n,t)===e)return n/1e3}return(l-(u[1]??0))/1e3}function Fn(e,t,n,r=!1,i=!1){let a=t.time_format===`12`||t.time_format!==`24`&&void 0;return new Intl.DateTimeFormat(t.language,{timeZone:n,weekday:`short`,...i?{}:{day:`numeric`,month:`short`,year:`numeric`},hour:`2-digit`,minute:`2-digit`,...r?{second:`2-digit`}:{},...a===void 0?{}:{hour12:a}}).format(new Date(e*1e3))}function J(e,t,n,r){var i=arguments.length,a=i<3?t:r===null?r=Object.getOwnPropertyDescriptor(t,n):r,o;if(typeof Reflect==`object`&&typeof Reflect.decorate==`function`)a=Reflect.decorate(e,t,n,r);else for(var s=e.length-1;s>=0;s--)(o=e[s])&&(a=(i<3?o(a):i>3?o(t,n,a):o(t,n))||a);return i>3&&a&&Object.defineProperty(t,n,a),a}var Y=class e extends M{constructor(...e){super(...e),this.revision=0,this.unit=``,this.strings=new yn(this,()=>this.hass)}timeZone(){let e=Intl.DateTimeFormat().resolvedOptions().timeZone;return this.hass?.locale?.time_zone===`local`?e:this.hass?.config.time_zone??e}willUpdate(){let t=this.view;t!==void 0&&t!==this.styledView&&(this.styledView=t,s(this.renderRoot,[...e.elementStyles,t.historyBarStyles]))}render(){let e=this.controller;if(e===void 0)return O;let t=this.hass?.locale??{language:this.hass?.language??`en`},n=this.timeZone(),r=this.view,i=e.mode===`history`&&r!==void 0&&e instanceof r.TimeController?e:void 0,a=i!==void 0,o=Fn(e.shownTimeMs()/1e3,t,n,!1,!a),s=this.strings.t;return E`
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
        ${i!==void 0&&r!==void 0?r.renderHistoryChoices(i,s):E`<span class="time live-time">${o}</span>`}
      </div>
      ${i!==void 0&&r!==void 0?r.renderHistoryRows(this,i,o,n,s):O}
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
  `}};J([N({attribute:!1})],Y.prototype,`controller`,void 0),J([N({attribute:!1})],Y.prototype,`view`,void 0),J([N({attribute:!1})],Y.prototype,`hass`,void 0),J([N({type:Number})],Y.prototype,`revision`,void 0),J([N()],Y.prototype,`unit`,void 0),customElements.get(`roomcanvas-time-bar`)===void 0&&customElements.define(`roomcanvas-time-bar`,Y);var In=class{constructor(e,t=Date.now){this.openHistory=e,this.now=t,this.mode=`live`,this.threshold={enabled:!1,value:0,below:!1},this.shares=void 0,this.roles=void 0,this.series={},this.steps=[],this.range={start:0,end:1}}values(){}shownTimeMs(){return this.now()}setMode(e){e===`history`&&this.openHistory()}},Ln;function Rn(){try{return document.createElement(`canvas`).getContext(`webgl2`)}catch{return null}}function zn(){if(Ln===void 0){let e=Rn();Ln=e!==null,e?.getExtension(`WEBGL_lose_context`)?.loseContext()}return Ln}var X={columns:12,rows:6,min_columns:6,min_rows:4},Bn={rowHeight:56,rowGap:8};function Vn(e,t=Bn){return e>0?Math.ceil(e/(t.rowHeight+t.rowGap)):0}function Hn(e){return 6+(e>0?Math.ceil(e/50):0)}function Un(e,t,n=Bn){let r=Vn(e,n);if(r===0)return{...X};let i=Math.max(X.min_rows,t??X.rows);return{...X,rows:i+r,min_rows:i+r}}function Wn(e){let{grid_options:t,layout_options:n}=e,r=t?.rows??n?.grid_rows;return typeof r==`number`&&r>0?r:void 0}function Gn(e){let t=(t,n)=>{let r=e.getPropertyValue(t).trim();return r.endsWith(`px`)&&parseFloat(r)||n};return{rowHeight:t(`--row-height`,Bn.rowHeight),rowGap:t(`--row-gap`,Bn.rowGap)}}var Kn=`M17,18V5H7V18L12,15.82L17,18M17,3A2,2 0 0,1 19,5V21L12,18L5,21V5C5,3.89 5.9,3 7,3H17M11,7H13V9H15V11H13V13H11V11H9V9H11V7Z`,qn=`M19,21H8V7H19M19,5H8A2,2 0 0,0 6,7V21A2,2 0 0,0 8,23H19A2,2 0 0,0 21,21V7A2,2 0 0,0 19,5M16,1H4A2,2 0 0,0 2,3V17H4V3H16V1Z`,Jn=e=>E`<svg viewBox="0 0 24 24" aria-hidden="true"><path d=${e} fill="currentColor" /></svg>`;function Yn(e,t,n,r,i){return E`${e.length+t.length===0?O:E`<div class="views" role="toolbar" aria-label=${i(`card.views.toolbar`)}>
          ${e.map(e=>E`<button
                type="button"
                class="view-chip"
                @click=${()=>{r.select(e)}}
              >
                ${e.name}
              </button>`)}
          ${t.map(e=>E`<span class="view-chip saved">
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
                  ${Jn(qn)}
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
          ${n===void 0?O:E`<span class="view-notice">${n}</span>`}
        </div>`}
    <button
      class="save-view"
      type="button"
      title=${i(`card.views.save`)}
      aria-label=${i(`card.views.save`)}
      @click=${r.save}
    >
      ${Jn(Kn)}
    </button>`}function Xn(e,t,n){return E`<div class="view-yaml" role="dialog" aria-label=${n(`card.views.yaml`)}>
    <textarea readonly rows="3" .value=${e} @focus=${Zn}></textarea>
    <button type="button" @click=${t}>${n(`card.views.close`)}</button>
  </div>`}function Zn(e){e.target.select()}var Qn=o`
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
`,Z=[.949,.945,.933],$n=[.843,.188,.122],er=[.129,.4,.675];function tr(e,t){let n=Math.min(1,Math.max(0,e)),r=t?er:$n,i=(e,t)=>e+(t-e)*n;return[i(Z[0],r[0]),i(Z[1],r[1]),i(Z[2],r[2])]}function nr(e,t,n,r=`en`){return e==null?`–`:`${new Intl.NumberFormat(r,{maximumFractionDigits:0}).format(e*100)} % ${n?`below`:`above`} ${t}`}var rr=`outside`,Q;function ir(e,t,n,r,i){if(Q?.series===e&&Q.steps===r&&Q.quantity===n&&Q.end===i)return Q.out;let a=[];for(let[e,r]of Object.entries(t.sensors)){let t=r?.[n];t!==void 0&&a.push([e,t])}let o=t.outdoor[n];o!==void 0&&a.push([rr,o]);let s=[],c=[];for(let[e,r]of Object.entries(t.rooms)){let t=r?.[n];t!==void 0&&s.push([e,t]),r?.window!==void 0&&c.push([e,r.window])}let l=(t,n)=>{let r=e[t],i=r===void 0?-1:Kt(r,n);return i<0?null:r?.value[i]??null},u=r.map((e,t)=>{let n={};for(let[t,r]of a)n[t]=l(r,e);let o={};for(let[t,n]of s)o[t]=l(n,e);let u={};for(let[t,n]of c)u[t]=l(n,e);let d=r[t+1]??Math.max(i,e);return{length:Math.max(0,d-e),sources:n,rooms:o,windows:u}});return Q={series:e,steps:r,quantity:n,end:i,out:u},u}function ar(e){return+!e.every(e=>Math.abs(e-Math.round(e))<1e-6)}function or(e,t){return E`<div class="legend-scale">
    <div class="legend-bar" style="background: linear-gradient(${e})"></div>
    <div class="legend-ticks">
      ${t.map(e=>E`<span style="left: ${(e.position*100).toFixed(2)}%">${e.label}</span>`)}
    </div>
  </div>`}function sr(e,t,n,r,i){let{spec:a,unit:o,kind:s}=t,c=Ge(a,n),l=ar(c.ticks.map(e=>e.value)),u=ar([a.min,a.max]),d=i(`choice.quantity.${e}`),f=i(`card.legend.range.${s}`,{min:H(a.min,r,u,u),max:H(a.max,r,u,u),unit:o});return E`<div class="legend" aria-label=${i(`card.legend.scale`,{quantity:d})}>
    <span class="legend-title"
      >${d} (${o})<span
        class="legend-range ${s}"
        title=${i(s===`auto`?`card.legend.range_auto_title`:`card.legend.range_set_title`)}
        >${f}</span
      ></span
    >
    ${c.below===null?O:E`<span class="out below" title=${i(`card.legend.below`)}
            >◀ ${U(c.below,o,r)}</span
          >`}
    ${or(c.gradient,c.ticks.map(e=>({label:H(e.value,r,l,l),position:e.position})))}
    ${c.above===null?O:E`<span class="out above" title=${i(`card.legend.above`)}
            >${U(c.above,o,r)} ▶</span
          >`}
  </div>`}var cr=[0,25,50,75,100];function lr(e,t,n,r){let i=e.below?er:$n,a=r(e.below?`card.legend.share_below`:`card.legend.share_above`,{value:U(e.value,t,n)});return E`<div class="legend share" aria-label=${a}>
    <span class="legend-title"
      >${a}<span class="legend-range">${r(`card.legend.share_range`)}</span></span
    >
    ${or(`to right, ${L(Z)} 0%, ${L(i)} 100%`,cr.map(e=>({label:H(e,n,0,0),position:e/100})))}
  </div>`}var ur=o`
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
`,dr=`M12 5V1L7 6l5 5V7a6 6 0 1 1-6 6H4a8 8 0 1 0 8-8z`;function fr(e,t){return E`<button
    class="reset"
    type="button"
    title=${t(`card.stage.reset`)}
    aria-label=${t(`card.stage.reset`)}
    @click=${e}
  >
    <svg viewBox="0 0 24 24" aria-hidden="true">
      <path d=${dr} fill="currentColor" />
    </svg>
  </button>`}function pr(e,t,n){return E`<label class="slice" title=${n(`card.stage.slice_title`)}>
    <input
      type="range"
      min=${kt[0]}
      max=${kt[1]}
      step="0.05"
      .value=${String(e)}
      aria-label=${n(`card.stage.slice`)}
      @input=${e=>{let n=Number(e.target.value);Number.isFinite(n)&&t(n)}}
    />
    <span>${e.toFixed(2)} m</span>
  </label>`}function mr(e){let t=e.getBoundingClientRect();return[...e.children].flatMap(e=>e instanceof HTMLCanvasElement||e.matches(`.point-bubble, .point-marker`)?[]:e.matches(`.views`)?[...e.children]:[e]).flatMap(e=>{let n=e.getBoundingClientRect();return n.width===0||n.height===0?[]:[{left:n.left-t.left,top:n.top-t.top,right:n.right-t.left,bottom:n.bottom-t.top}]})}var hr=o`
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
`;function gr(e){return e instanceof gt?{kind:`choose-home`,homes:e.homes}:{kind:`failed`,message:e instanceof Error?e.message:String(e)}}var _r=new Set([`surfaces`,`volume`,`slice`]);function vr(e){return _r.has(e)}function yr(e,t,n){switch(e.kind){case`no-webgl2`:return E`<p class="message" role="alert">${n(`card.status.no_webgl2`)}</p>`;case`failed`:return E`<p class="message" role="alert">
        ${n(`card.status.failed`,{message:e.message})}
      </p>`;case`context-lost`:return E`<p class="status">${n(`card.status.context_lost`)}</p>`;case`choose-home`:return O;case`idle`:return E`<p class="status">${n(`card.status.starting`)}</p>`;case`loading`:{let t=e.total>0?e.loaded/e.total:0;return E`<div
          class="progress"
          role="progressbar"
          aria-valuemin="0"
          aria-valuemax="100"
          aria-valuenow=${Math.round(t*100)}
        >
          <div class="progress-bar" style="width: ${(t*100).toFixed(1)}%"></div>
        </div>
        <p class="status">${n(`card.status.loading`,{percent:Math.round(t*100)})}</p>`}case`ready`:return t===void 0?O:E`<p class="status">${n(`card.status.fallback.${t}`)}</p>`}}function br(e,t){return e.kind===`choose-home`?E`<div class="choose-home" role="alert">
    <p>${t(`card.status.choose_home.title`,{count:e.homes.length})}</p>
    <ul>
      ${e.homes.map(e=>E`<li>${e.title} <code>entry: ${e.entry_id}</code></li>`)}
    </ul>
    <p>${t(`card.status.choose_home.how`)}</p>
  </div>`:O}var xr=o`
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
`,Sr=[En,Qn,o`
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
`,hr,ur,xr];function Cr(e,t){return e===t?!1:e===void 0||t===void 0||e.connection!==t.connection||e.themes!==t.themes||e.language!==t.language||e.config.time_zone!==t.config.time_zone||e.user?.id!==t.user?.id||JSON.stringify(e.config.unit_system)!==JSON.stringify(t.config.unit_system)||JSON.stringify(e.locale)!==JSON.stringify(t.locale)}function wr(e){return e===void 0?``:`${e.language} ${e.config.unit_system.temperature}`}var Tr=[500,1e3,2e3,5e3,1e4],Er=class{constructor(e,t){this.onValues=e,this.onError=t,this.generation=0,this.attempts=0,this.reloaded=!1}start(e,t){this.stop();let n=++this.generation,r=()=>{this.retryTimer=void 0,e.subscribeMessage(e=>{if(n===this.generation){if(`values`in e){this.attempts=0;let t=this.reloaded;this.reloaded=!1,this.onValues(e.values,t)}else this.unsubscribe=void 0,this.reloaded=!0,this.retry(r)}},{type:`roomcanvas/subscribe`,entry_id:t},{resubscribe:!0}).then(e=>{n===this.generation?this.unsubscribe=e:e().catch(()=>void 0)}).catch(e=>{n===this.generation&&(this.onError(e),this.retry(r))})};r()}retry(e){let t=Tr[Math.min(this.attempts,Tr.length-1)]??1e4;this.attempts+=1,this.retryTimer=setTimeout(e,t)}stop(){this.generation+=1,this.retryTimer!==void 0&&clearTimeout(this.retryTimer),this.retryTimer=void 0,this.attempts=0,this.reloaded=!1;let e=this.unsubscribe;this.unsubscribe=void 0,e!==void 0&&e().catch(()=>void 0)}};function Dr(e,t,n){let r={};for(let i of t){let t=e?.rooms[i.id]?.[n];r[i.id]=t?.value??null}return r}function Or(e,t,n){let r={};for(let i of t){let t=e?.sensors[i.sensor]?.[n]?.value;r[i.sensor]=typeof t==`number`?t:null}return r}function kr(e,t,n){let r={};for(let i of t){let t=e?.rooms[i.id]?.[n];r[i.id]=t===void 0||t.boundary===null?null:{value:t.boundary,gain:t.boundary_gain}}return r}var Ar=.5;function jr(e,t,n,r,i,a=!1){if(i===null||!Number.isFinite(i))return null;if(t.outdoor||e.rule===`outdoor`)return{value:i,gain:1};let o=e.rooms[t.id];return o===void 0?null:o.always_open||a?{value:i,gain:1}:n!==`temperature`||r===null||!Number.isFinite(r)?null:{value:r-o.k*(r-i),gain:e.closed_gain}}var Mr=class{constructor(e,t){this.host=e,this.reloaded=t,this.client=new Er((e,t)=>{let n=this.values;this.values=e,this.host.requestUpdate(`live`,n),t&&this.reloaded()},e=>{console.warn(`RoomCanvas: the live values could not be subscribed to`,e)}),e.addController(this)}hostDisconnected(){this.stop()}start(e,t){this.entry=t,this.follow(e)}follow(e){this.entry!==void 0&&e!==this.connection&&(this.connection=e,e!==void 0&&this.client.start(e,this.entry))}stop(){this.client.stop(),this.entry=void 0,this.connection=void 0,this.values=void 0}};function Nr(){let e={type:Qe,name:$e,description:B(void 0,`card.picker.description`),preview:!0,documentationURL:et};Dn(e),V(void 0).then(()=>{e.description=B(void 0,`card.picker.description`)})}var Pr=6,Fr=class{constructor(e,t){this.host=e,this.target=t,this.hoverPoint=null,this.closeBubble=()=>{this.setBubble(void 0)},this.showDetails=()=>{let e=this.bubble?.entityId;e!==void 0&&this.moreInfo(e)},this.onPointerDown=e=>{this.pointerDown={x:e.clientX,y:e.clientY,id:e.pointerId}},this.onPointerUp=e=>{let t=this.pointerDown;if(this.pointerDown=void 0,t?.id!==e.pointerId||Math.hypot(e.clientX-t.x,e.clientY-t.y)>Pr)return;let n=this.target.scene();if(n===void 0)return;let r=n.canvas.getBoundingClientRect(),i=e.clientX-r.left,a=e.clientY-r.top;if(this.target.readsPoints()){this.openBubble(n,i,a);return}let o=n.roomAt(i,a),s=o===null?void 0:this.target.entityOf(o);s!==void 0&&this.moreInfo(s)},this.onPointerMove=e=>{if(e.pointerType!==`mouse`||e.buttons!==0)return;let t=e.currentTarget.getBoundingClientRect();this.hoverPoint={x:e.clientX-t.left,y:e.clientY-t.top},this.hoverRequest??=requestAnimationFrame(()=>{this.hoverRequest=void 0,this.updateHover()})},this.onPointerLeave=()=>{this.hoverPoint=null,this.updateHover()},this.onKeyDown=e=>{e.key===`Escape`&&this.closeBubble()},this.onDocumentPointerDown=e=>{this.bubble!==void 0&&!e.composedPath().includes(this.host)&&this.closeBubble()},e.addController(this)}hostConnected(){document.addEventListener(`keydown`,this.onKeyDown),document.addEventListener(`pointerdown`,this.onDocumentPointerDown)}hostDisconnected(){document.removeEventListener(`keydown`,this.onKeyDown),document.removeEventListener(`pointerdown`,this.onDocumentPointerDown)}attach(e){this.detach(),this.canvas=e,e.addEventListener(`pointerdown`,this.onPointerDown),e.addEventListener(`pointerup`,this.onPointerUp),e.addEventListener(`pointermove`,this.onPointerMove),e.addEventListener(`pointerleave`,this.onPointerLeave)}detach(){let e=this.canvas;e!==void 0&&(e.removeEventListener(`pointerdown`,this.onPointerDown),e.removeEventListener(`pointerup`,this.onPointerUp),e.removeEventListener(`pointermove`,this.onPointerMove),e.removeEventListener(`pointerleave`,this.onPointerLeave)),this.canvas=void 0,this.hoverRequest!==void 0&&cancelAnimationFrame(this.hoverRequest),this.hoverRequest=void 0,this.pointerDown=void 0,this.setBubble(void 0)}refreshBubble(){let e=this.bubble,t=this.target.scene();if(e===void 0||t===void 0)return;let n=this.target.format(t.surfaceValue(e.samplePoint));n!==void 0&&n!==e.value&&this.setBubble({...e,value:n})}placeBubble(){let e=this.bubble;e!==void 0&&this.setBubble({...e})}setBubble(e){if(e===this.bubble)return;let t=this.target.scene();this.bubble=e===void 0||t===void 0?e:Ir(e,t);let n=this.bubble?.placement?.hidesChip===!0?this.bubble.room:null;t?.hideLabel(n)===!0&&this.target.requestRender(),this.host.requestUpdate()}moreInfo(e){this.host.dispatchEvent(new CustomEvent(`hass-more-info`,{detail:{entityId:e},bubbles:!0,composed:!0}))}openBubble(e,t,n){let r=e.surfacePointAt(t,n);r===null?this.closeBubble():(this.setBubble({x:t,y:n,point:r.point,samplePoint:r.samplePoint,room:r.room,roomName:this.target.roomName(r.room),value:``,entityId:this.target.entityOf(r.room)}),this.refreshBubble())}updateHover(){let e=this.target.scene();if(e===void 0)return;let t=this.hoverPoint,n=t===null?null:e.roomAt(t.x,t.y);e.setHighlight(n)&&this.target.requestRender(),e.canvas.style.cursor=n===null?``:`pointer`}};function Ir(e,t){let n=t.labelLayout(),r=n.find(t=>t.room===e.room)?.box,i=n.filter(t=>t.room!==e.room).map(e=>e.box),a={width:t.canvas.clientWidth,height:t.canvas.clientHeight};return{...e,placement:wn(e,a,r,i)}}function Lr(e){let t=new Set(e.bundle.rooms.filter(e=>e.outdoor).map(e=>e.id));return{rooms:e.bundle.rooms.filter(e=>!e.outdoor),sensors:e.bundle.sensors.filter(e=>!e.outdoor&&(e.room===void 0||!t.has(e.room)))}}var Rr;function zr(e,t,n){let r=n.roles;if(r===void 0)return[];let i=[r,t,e];if(Rr?.series===n.series&&i.every((e,t)=>Rr?.key[t]===e))return Rr.extent;let{rooms:a,sensors:o}=Lr(e),s=1/0,c=-1/0;for(let e of[...a.map(e=>r.rooms[e.id]?.[t]),...o.map(e=>r.sensors[e.sensor]?.[t])])for(let t of(e===void 0?void 0:n.series[e]?.value)??[])t<s&&(s=t),t>c&&(c=t);let l=s<=c?[s,c]:[];return Rr={series:n.series,key:i,extent:l},l}function Br(e,t,n,r){let{rooms:i,sensors:a}=Lr(e);if(r.mode===`history`){let n=zr(e,t,r);if(n.length>0)return n;let o=r.values();return o===void 0?[]:[...i.map(e=>o.rooms[e.id]??null),...a.map(e=>o.sensors[e.sensor]??null)]}return[...Object.values(Dr(n,i,t)),...Object.values(Or(n,a,t))]}var Vr=class{constructor(){this.key=``}update(e,t,n,r){let i=JSON.stringify([t,n,e.min,e.max,e.comfort]);i!==this.key&&(this.key=i,this.range=void 0);let a=Xe(r,t,n,e,this.range);return r.some(e=>e!==null&&Number.isFinite(e))&&(this.range=a),a}},Hr=class{constructor(e,t){this.host=e,this.target=t,this.onScreen=!1,this.pending=!1,this.onContextLost=e=>{e.preventDefault(),this.target.lost()},this.onContextRestored=()=>{this.target.restored()&&this.request()},this.onVisibilityChange=()=>{document.visibilityState===`visible`&&(this.target.shown(),this.pending&&this.request())},e.addController(this)}hostConnected(){document.addEventListener(`visibilitychange`,this.onVisibilityChange)}hostDisconnected(){document.removeEventListener(`visibilitychange`,this.onVisibilityChange)}canDraw(){return this.onScreen&&document.visibilityState===`visible`}observe(e,t){this.reset(),this.canvas=t,t.addEventListener(`webglcontextlost`,this.onContextLost),t.addEventListener(`webglcontextrestored`,this.onContextRestored),this.resizeObserver=new ResizeObserver(()=>{this.target.resized(e.clientWidth,e.clientHeight)&&this.request(!0)}),this.resizeObserver.observe(e),this.intersectionObserver=new IntersectionObserver(e=>{this.onScreen=e.some(e=>e.isIntersecting),this.onScreen&&(this.target.shown(),this.pending&&this.request())}),this.intersectionObserver.observe(e)}request(e=!1){this.pending=!0,this.canDraw()&&this.target.ready()&&(e?this.drawFrame():this.frameRequest??=requestAnimationFrame(()=>{this.frameRequest=void 0,this.drawFrame()}))}reset(){this.canvas?.removeEventListener(`webglcontextlost`,this.onContextLost),this.canvas?.removeEventListener(`webglcontextrestored`,this.onContextRestored),this.canvas=void 0,this.resizeObserver?.disconnect(),this.resizeObserver=void 0,this.intersectionObserver?.disconnect(),this.intersectionObserver=void 0,this.frameRequest!==void 0&&cancelAnimationFrame(this.frameRequest),this.frameRequest=void 0,this.pending=!1,this.onScreen=!1}drawFrame(){if(!this.pending||!this.target.ready())return;this.pending=!1;let e=this.target.draw();this.host.dispatchEvent(new Event(`roomcanvas-rendered`)),e&&this.request()}};async function Ur(e,t,n,r){let i;try{let a=import(`./scene-chunk-Co5MC8fD.js`),o=await hn(e,t.entry);if(performance.mark(`roomcanvas-home-answered`),!r.current())return;r.home(o);let s=o.bundle.distance_volumes,c=_r.has(t.mode)&&xt(s)?s:void 0,l=await _n(e,o,(e,t)=>{r.progress(e,t)},c?.images.map(e=>e.file)??[]);performance.mark(`roomcanvas-files-fetched`);let{HomeScene:u,SunTracker:d}=await a;if(!r.current())return;if(i=new u,await i.load({bundle:o.bundle,model:l.model,structure:l.structure,...c===void 0?{}:{distances:{spec:c,images:l.distanceImages,power:o.idw_power,rule:o.boundaries.rule}}},{wallHeight:t.wall_height,ceiling:t.ceiling,labels:t.labels,sensors:t.sensors,field:Kr(t),sliceHeight:n.sliceHeight,...n.volume===void 0?{}:{volume:n.volume}}),performance.mark(`roomcanvas-scene-built`),!r.current()){i.dispose();return}return{home:o,scene:i,surfaces:c!==void 0,sun:new d}}catch(e){throw i?.dispose(),e}}function Wr(e,t){if(e.mode!==`volume`||t===void 0)return;let{min:n,comfort:r,max:i}=t;return{transfer:Ft({transfer:e.transfer,min:n,comfort:r,max:i,threshold:e.threshold??Pt(r,i),opacity:e.opacity})}}function Gr(e){return JSON.stringify([Kr(e),e.entry,e.wall_height,e.ceiling,e.labels,e.sensors])}function Kr(e){return e.mode===`volume`||e.mode===`slice`?e.mode:`surfaces`}function qr(e){return JSON.stringify([e.files,e.boundaries,e.idw_power])}var Jr=[.74,.74,.74],Yr=[.96,.96,.96],Xr=256,Zr=new Map;function Qr(e){let t=Zr.get(e);return t===void 0&&(t=Array.from({length:Xr},(t,n)=>I(Ie[e],n/255)),Zr.set(e,t)),t}function $r(e,t,n,r){let i=r.values();return i===void 0?r.mode===`history`?{}:Dr(n,e.bundle.rooms,t):i.rooms}function ei(e){let{home:t,quantity:n,scale:r,language:i,time:a}=e,o=$r(t,n,e.live,a),s=a.values(),c=a.mode===`history`,l=c&&a.threshold.enabled?a.threshold:void 0,u=l===void 0?void 0:a.shares??{},d=e.mode!==`plain`,f=d&&!e.surfaces,p={};for(let n of t.bundle.rooms){if(u!==void 0&&l!==void 0){let e=u[n.id];p[n.id]={name:n.name,value:nr(e,U(l.value,r.unit,i),l.below,i),colour:e==null?Jr:tr(e,l.below),reading:e??null};continue}let t=o[n.id]??null,a=t===null?Jr:d?Re(r.spec,t):null;p[n.id]={name:n.name,value:U(t,r.unit,i),colour:f||e.surfaces&&t!==null?a:null,reading:t}}let ee=c?Object.fromEntries(t.bundle.sensors.map(e=>[e.sensor,s?.sensors[e.sensor]??null])):Or(e.live,t.bundle.sensors,n),m={};for(let[e,t]of Object.entries(ee))m[e]=t===null?null:d?Re(r.spec,t):Yr;let h={rooms:p,sensors:m};if(!e.surfaces)return h;if(h.threshold=l===void 0?null:ni(e,l),u===void 0){let i=c?s?.outdoor??null:e.live?.outdoor[n]?.value??null,a=c?ti(t,n,s?.rooms??{},i,s?.windows??{}):kr(e.live,t.bundle.rooms,n);h.surfaces={sources:{...ee},boundaries:a,outdoor:i,scale:r.spec,diverging:F(r.spec.scale),ramp:Qr(r.spec.scale),power:t.idw_power}}return h}function ti(e,t,n,r,i){let a={};for(let o of e.bundle.rooms)a[o.id]=jr(e.boundaries,o,t,n[o.id]??null,r,(i[o.id]??0)>=Ar);return a}function ni(e,t){let{home:n,quantity:r,time:i}=e,a=i.roles;return a===void 0?null:{value:t.value,below:t.below,steps:ir(i.series,a,r,i.steps,i.range.end).map(e=>{let t=e.sources.outside??null,i=ti(n,r,e.rooms,t,e.windows);return{...e,boundaries:i,outdoor:t}}),none:Z,full:t.below?er:$n}}function ri(e,t){let n={};for(let[r,i]of Object.entries(t.rooms)){let t=e?.rooms[r];(t?.value!==i.value||t.reading!==i.reading||t.name!==i.name||t.colour?.join()!==i.colour?.join())&&(n[r]=i)}let r={rooms:n,sensors:t.sensors};return t.surfaces!==void 0&&(r.surfaces=t.surfaces),t.threshold!==void 0&&(r.threshold=t.threshold),r}function ii(e){return[ai(e[0]),ai(e[1]),ai(e[2])]}function ai(e){let t=Math.round(e*1e3)/1e3;return Object.is(t,-0)?0:t}function oi(e){return/^[A-Za-z0-9][A-Za-z0-9 _.()/-]*$/.test(e)&&!/^(true|false|null|yes|no|on|off|~)$/i.test(e)&&!/^[-+.\d]/.test(e)&&!e.endsWith(` `)?e:JSON.stringify(e)}function si(e){let t=e=>`[${ii(e).join(`, `)}]`;return`- name: ${oi(e.name)}\n  position: ${t(e.position)}\n  target: ${t(e.target)}\n`}function ci(e){for(let t=1;;t+=1){let n=`View ${t}`;if(!e.includes(n))return n}}function li(e){return`roomcanvas-card.views.${e}`}var ui=class{constructor(e,t){this.storage=e,this.entryId=t}list(){let e;try{e=this.storage?.getItem(li(this.entryId))??null}catch{return[]}if(e===null)return[];try{return tn(JSON.parse(e))}catch{return[]}}save(e,t,n=[]){let r=this.list();if(r.length>=20)return;let i={name:ci([...n,...r.map(e=>e.name)]),position:ii(e),target:ii(t)};return this.write([...r,i])?i:void 0}remove(e){let t=this.list(),n=t.filter(t=>t.name!==e);n.length!==t.length&&this.write(n)}write(e){try{return e.length===0?this.storage?.removeItem(li(this.entryId)):this.storage?.setItem(li(this.entryId),JSON.stringify(e)),this.storage!==void 0}catch{return!1}}},di=2500,fi=class{constructor(e,t){this.host=e,this.target=t,this.saved=[],this.handlers={select:e=>{this.target.moving(),this.target.scene()?.setView(e,!0)&&this.target.requestRender()},save:()=>{let e=this.target.scene()?.cameraPose;if(e===void 0||this.store===void 0)return;let t=this.target.configured().map(e=>e.name),n=this.store.save(e.position,e.target,t);this.saved=this.store.list();let r=this.target.t;this.showNotice(n===void 0?r(`card.views.not_kept`):r(`card.views.saved`,{name:n.name}))},copy:e=>{let t=si(e),n=navigator.clipboard;n===void 0?this.setYaml(t):n.writeText(t).then(()=>{this.showNotice(this.target.t(`card.views.copied`,{name:e.name}))},()=>{this.setYaml(t)})},remove:e=>{this.store?.remove(e.name),this.saved=this.store?.list()??[],this.host.requestUpdate()}},e.addController(this)}hostDisconnected(){clearTimeout(this.noticeTimer),this.notice=void 0}open(e){this.store=new ui(pi(),e),this.saved=this.store.list(),this.host.requestUpdate()}close(){this.store=void 0,this.yamlText=void 0}render(){let e=this.target.t,t=Yn(this.target.configured(),this.saved,this.notice,this.handlers,e);return this.yamlText===void 0?[t]:[t,Xn(this.yamlText,()=>{this.setYaml(void 0)},e)]}setYaml(e){this.yamlText=e,this.host.requestUpdate()}showNotice(e){this.notice=e,this.host.requestUpdate(),clearTimeout(this.noticeTimer),this.noticeTimer=window.setTimeout(()=>{this.notice=void 0,this.host.requestUpdate()},di)}};function pi(){try{return window.localStorage}catch{return}}var $=class extends M{constructor(...e){super(...e),this.strings=new yn(this,()=>this.hass),this.sceneStatus={kind:`idle`},this.live=new Mr(this,()=>{this.reloadIfHomeChanged()}),this.timeRevision=0,this.extraHeight=0,this.askedRows=Un(0,void 0).rows,this.watchedBar=null,this.barObserver=new ResizeObserver(()=>{this.fitHistory()}),this.sceneGeneration=0,this.sceneKey=``,this.themeKey=``,this.surfacesShown=!1,this.colourRange=new Vr,this.labelRevision=0,this.requestRender=()=>{this.renderScheduler.request()},this.renderScheduler=new Hr(this,{ready:()=>this.scene!==void 0&&this.sceneStatus.kind!==`context-lost`,draw:()=>{let e=this.scene;if(e===void 0)return!1;let t=e.render(this.history?.playing!==!0);return e.labelRevision!==this.labelRevision&&(this.labelRevision=e.labelRevision,this.pointer.placeBubble()),t},shown:()=>{this.history?.wake()},resized:(e,t)=>this.scene?.resize(e,t)===!0&&(this.pointer.closeBubble(),!0),lost:()=>{this.sceneStatus.kind===`ready`&&(this.sceneStatus={kind:`context-lost`})},restored:()=>this.sceneStatus.kind===`context-lost`&&(this.sceneStatus={kind:`ready`},this.scene?.contextRestored(),!0)}),this.pointer=new Fr(this,{scene:()=>this.scene,readsPoints:()=>this.surfacesShown,entityOf:e=>{let t=this.config?.quantity;return t===void 0?void 0:this.home?.rooms[e]?.[t]},roomName:e=>this.home?.bundle.rooms.find(t=>t.id===e)?.name??e,format:e=>{let t=this.unit();return t===void 0?void 0:U(e,t,this.hass?.language??`en`)},requestRender:this.requestRender}),this.views=new fi(this,{scene:()=>this.scene,configured:()=>this.config?.views??[],moving:this.pointer.closeBubble,requestRender:this.requestRender,t:this.strings.t}),this.timeHost={timeChanged:()=>{this.pushValues(),this.updateSun()},stateChanged:()=>{this.timeRevision+=1,this.history?.playing!==!0&&this.scene?.antialiased===!1&&this.requestRender()},canAnimate:()=>this.renderScheduler.canDraw()},this.liveTime=new In(()=>{this.openHistory()}),this.onSliceHeight=e=>{this.sliceHeight=e,this.scene?.setSliceHeight(e)&&this.requestRender()},this.onResetView=()=>{this.pointer.closeBubble();let e=this.config?.views.find(e=>e.name===this.config?.view);(e===void 0?this.scene?.resetView():this.scene?.setView(e,!0))===!0&&this.requestRender()}}get time(){return this.history??this.liveTime}setConfig(e){this.config=un(e),this.configuredRows=Wn(e),this.history?.configure(this.config)}getCardSize(){return Hn(this.extraHeight)}getGridOptions(){return Un(this.extraHeight,this.configuredRows,Gn(getComputedStyle(this)))}static getStubConfig(){return dn()}static async getConfigElement(){return vn()}connectedCallback(){super.connectedCallback(),this.sceneStatus.kind===`idle`&&this.requestUpdate()}disconnectedCallback(){super.disconnectedCallback(),this.barObserver.disconnect(),this.watchedBar=null,this.sunTracker?.stop(),this.teardownScene()}shouldUpdate(e){return e.size!==1||!e.has(`hass`)||Cr(e.get(`hass`),this.hass)}willUpdate(){if(!this.barBelow())this.liveHeights=void 0;else if(this.liveHeights===void 0){let e=this.stage?.clientHeight??0,t=this.frame?.clientHeight??0;e>0&&t>0&&(this.liveHeights={card:t,stage:e})}}updated(e){if(this.fitHistory(),this.config===void 0||this.hass===void 0||!this.isConnected)return;let t=Gr(this.config);if(this.sceneStatus.kind!==`idle`&&t!==this.sceneKey&&this.teardownScene(),this.sceneStatus.kind===`idle`){this.sceneKey=t,this.startScene();return}this.home!==void 0&&this.history?.setContext(this.hass,this.home.entry_id,this.config.quantity,this.unit()),this.live.follow(this.hass.connection);let n=e.get(`hass`);e.has(`hass`)&&n?.themes!==this.hass.themes&&this.applyTheme();let r=e,i=e.has(`hass`)&&wr(this.hass)!==wr(n);(r.has(`live`)||r.has(`config`)||i)&&this.pushValues()}render(){let e=this.config,t=this.sceneStatus.kind===`ready`,n=this.pointer.bubble,r=this.strings.t;return E`
      <ha-card>
        ${e?.title?E`<h1 class="title">${e.title}</h1>`:O}
        <div class="stage">
          ${br(this.sceneStatus,r)}
          ${t?fr(this.onResetView,r):O}
          ${t&&e?.mode===`slice`&&this.surfacesShown?pr(this.sliceHeight??e.slice_height,this.onSliceHeight,r):O}
          ${this.time.mode===`live`?this.renderTimeBar(!0):O}
          ${t?this.views.render():O}
          ${t&&n!==void 0?Tn(n,this.stage?.clientWidth??0,this.pointer.showDetails,this.pointer.closeBubble,r):O}
        </div>
        ${this.renderLegend()} ${this.time.mode===`live`?O:this.renderTimeBar(!1)}
        ${yr(this.sceneStatus,this.fieldFallback(),r)}
      </ha-card>
    `}barBelow(){return this.config?.time_bar===!0&&this.sceneStatus.kind===`ready`&&this.time.mode===`history`}fitHistory(){let{frame:e,stage:t,liveHeights:n}=this;if(e===null||t===null)return;t.classList.toggle(`kept`,n!==void 0),t.style.height=n===void 0?``:`${String(n.stage)}px`;let r=e.querySelector(`:scope > roomcanvas-time-bar`);r!==this.watchedBar&&(this.watchedBar!==null&&this.barObserver.unobserve(this.watchedBar),r!==null&&this.barObserver.observe(r),this.watchedBar=r);let i=0;if(n!==void 0){i=n.stage-n.card;for(let n of e.children){if(n===t||!(n instanceof HTMLElement))continue;let e=getComputedStyle(n);i+=n.offsetHeight+parseFloat(e.marginTop)+parseFloat(e.marginBottom)}i=Math.max(0,Math.ceil(i))}if(i===this.extraHeight)return;this.extraHeight=i;let{rows:a}=this.getGridOptions();a!==this.askedRows&&(this.askedRows=a,this.layout===`grid`&&this.dispatchEvent(new Event(`card-updated`,{bubbles:!0,composed:!0})))}fieldFallback(){let e=this.config?.mode;return e!==void 0&&vr(e)&&!this.surfacesShown?e:void 0}unit(){let{config:e,hass:t}=this;return e===void 0||t===void 0?void 0:bt(e.quantity,t)}scaleSpec(){let{config:e,home:t}=this,n=this.unit();if(e===void 0||n===void 0)return;let r=t===void 0?[]:Br(t,e.quantity,this.live.values,this.time),i=this.colourRange.update(e,e.quantity,n,r);return{spec:Ze(e,i),unit:n,kind:i.kind}}renderTimeBar(e){return this.config?.time_bar!==!0||this.sceneStatus.kind!==`ready`?O:E`<roomcanvas-time-bar
      ?overlay=${e}
      .controller=${this.time}
      .view=${this.historyView}
      .hass=${this.hass}
      .revision=${this.timeRevision}
      .unit=${this.unit()??``}
    ></roomcanvas-time-bar>`}async openHistory(){let e=this.history??await this.loadHistory();e!==void 0&&this.config?.time_bar===!0&&e.setMode(`history`)}async loadHistory(){this.historyLoad??=import(`./history-bar-Best1TKV.js`);let e;try{e=await this.historyLoad}catch{this.historyLoad=void 0;return}if(this.history!==void 0)return this.history;let t=new e.TimeController(this.timeHost);this.addController(t),this.config!==void 0&&t.configure(this.config);let{hass:n,home:r,config:i}=this;return n!==void 0&&r!==void 0&&i!==void 0&&t.setContext(n,r.entry_id,i.quantity,this.unit()),this.history=t,this.historyView=e,t}renderLegend(){let e=this.config,t=this.home,n=this.scaleSpec();if(e===void 0||t===void 0||n===void 0||e.mode===`plain`||this.sceneStatus.kind!==`ready`)return O;let r=this.hass?.language??`en`;if(this.time.mode===`history`&&this.time.threshold.enabled)return lr(this.time.threshold,n.unit,r,this.strings.t);let i=this.live.values,a=Object.values($r(t,e.quantity,i,this.time));return sr(e.quantity,n,a,r,this.strings.t)}async startScene(){let e=this.hass,t=this.config;if(e===void 0||t===void 0)return;if(!zn()){this.sceneStatus={kind:`no-webgl2`};return}this.sceneStatus={kind:`loading`,loaded:0,total:0};let n=this.sceneGeneration,r=()=>n===this.sceneGeneration,i;try{i=await Ur(e,t,{sliceHeight:this.sliceHeight??t.slice_height,volume:Wr(t,this.scaleSpec()?.spec)},{current:r,home:t=>{this.live.start(e.connection,t.entry_id)},progress:(e,t)=>{r()&&this.sceneStatus.kind===`loading`&&(this.sceneStatus={kind:`loading`,loaded:e,total:t})}})}catch(e){if(!r())return;this.sceneStatus=gr(e);return}if(i===void 0)return;let{scene:a,home:o}=i;this.home=o,this.surfacesShown=i.surfaces,this.scene=a,this.stage?.prepend(a.canvas),this.pointer.attach(a.canvas),a.labelObstacles=()=>this.stage===null?[]:mr(this.stage),a.onAsyncChange=()=>{this.requestRender()},a.enableControls(()=>{this.pointer.closeBubble(),this.requestRender()}),this.views.open(o.entry_id);let s=t.views.find(e=>e.name===t.view);s!==void 0&&a.setView(s,!1),this.stage!==null&&this.renderScheduler.observe(this.stage,a.canvas),this.applyTheme(),this.sceneValues=void 0,this.pushValues(),this.sunTracker=i.sun,this.sunTracker.start(()=>{this.time.mode===`live`&&(this.updateSun(),this.timeRevision+=1)}),this.updateSun(),this.sceneStatus={kind:`ready`}}async reloadIfHomeChanged(){let e=this.hass,t=this.home;if(e!==void 0&&t!==void 0)try{let n=await hn(e,this.config?.entry);this.home===t&&qr(n)!==qr(t)&&(this.teardownScene(),this.requestUpdate())}catch{}}teardownScene(){this.sceneGeneration+=1,this.renderScheduler.reset(),this.pointer.detach(),this.views.close();let e=this.scene;e!==void 0&&(e.canvas.remove(),e.dispose(),this.scene=void 0),this.sceneValues=void 0,this.sunTracker?.stop(),this.sunTracker=void 0,this.surfacesShown=!1,this.themeKey=``,this.home=void 0,this.live.stop(),this.sceneStatus={kind:`idle`}}pushValues(){let{scene:e,home:t,config:n,hass:r}=this,i=this.scaleSpec();if(e===void 0||t===void 0||n===void 0||r===void 0||i===void 0)return;let a=ei({home:t,mode:n.mode,quantity:n.quantity,scale:i,language:r.language,surfaces:this.surfacesShown,live:this.live.values,time:this.time}),o=!1,s=Wr(n,i.spec);s!==void 0&&e.setVolumeSettings(s)&&(o=!0),e.setSliceHeight(this.sliceHeight??n.slice_height)&&(o=!0),o&&this.requestRender();let c=ri(this.sceneValues,a);this.sceneValues=a,e.update(c)&&this.requestRender(),this.pointer.refreshBubble()}applyTheme(){let e=this.stage;if(this.scene===void 0||e===null)return;let t=getComputedStyle(e),n={background:t.backgroundColor,foreground:t.color},r=`${n.background}|${n.foreground}`;r!==this.themeKey&&(this.themeKey=r,this.scene.setTheme(n)&&(this.sceneValues=void 0,this.pushValues(),this.requestRender()))}updateSun(){let e=this.scene,t=this.home?.bundle.location;e!==void 0&&t!==void 0&&this.sunTracker!==void 0&&this.sunTracker.update(e,t,this.time.shownTimeMs())&&this.requestRender()}static{this.styles=Sr}};J([N({attribute:!1})],$.prototype,`hass`,void 0),J([P()],$.prototype,`config`,void 0),J([P()],$.prototype,`sceneStatus`,void 0),J([P()],$.prototype,`home`,void 0),J([P()],$.prototype,`sliceHeight`,void 0),J([P()],$.prototype,`timeRevision`,void 0),J([Pe(`.stage`)],$.prototype,`stage`,void 0),J([Pe(`ha-card`)],$.prototype,`frame`,void 0),J([P()],$.prototype,`historyView`,void 0),On(Qe,$),Nr();export{pt as _,zt as a,E as b,Zt as c,Yt as d,Jt as f,B as g,It as h,Ht as i,Xt as l,qt as m,Pn as n,Vt as o,Gt as p,Nn as r,Ut as s,$ as t,Wt as u,Ve as v,o as x,O as y};