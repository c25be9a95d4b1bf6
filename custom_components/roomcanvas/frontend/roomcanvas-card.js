
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-ByN-Gzho.js";