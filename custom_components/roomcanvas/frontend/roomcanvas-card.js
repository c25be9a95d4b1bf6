
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-0PCqk1Qa.js";