
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-BHn_3Q5J.js";