<scene><lights>
    <light type="DIRECTIONAL" posX="1" posY="2" posZ="0" />
    <light type="POINT" X="3" Y="4" Z="5" />
</lights><group><models><model file="a.3d" /></models></group></scene>