
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-zRu2diUj.js";