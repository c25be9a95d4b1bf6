
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-ullxNm7V.js";