
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-jGU4vJap.js";