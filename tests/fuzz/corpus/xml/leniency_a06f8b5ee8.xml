<world><lights>
    <light type="point" constant="0" />
    <light type="point" linear="-1" />
</lights></world>