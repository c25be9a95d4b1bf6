
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-C1AeJh7m.js";