
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-BKd4DBNW.js";