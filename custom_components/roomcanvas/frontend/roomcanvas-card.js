
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-Dhio5yCl.js";