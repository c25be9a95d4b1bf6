
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-DeQ7RA_J.js";