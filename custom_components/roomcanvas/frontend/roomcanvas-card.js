
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-BSBAn75u.js";